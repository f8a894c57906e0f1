// A small streaming JSON writer for the scenes' `metrics` and fluid-demo's summary line; writes null for
// non-finite numbers so the output always parses.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace scenes {

/// Builds one JSON text in a string. Calls must nest correctly (beginObject/endObject, key before each
/// value inside an object); commas are inserted automatically.
class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    /// The key of the next value in the current object.
    JsonWriter& key(std::string_view name);

    /// A number with 9 significant digits (enough to round-trip a float); NaN and infinities become null.
    JsonWriter& number(double value);
    JsonWriter& integer(long long value);
    JsonWriter& boolean(bool value);
    JsonWriter& string(std::string_view value);
    JsonWriter& null();
    /// An array of numbers.
    JsonWriter& numbers(const std::vector<double>& values);

    /// The text written so far (complete once every begin has its end).
    const std::string& text() const { return text_; }

private:
    void beforeValue();
    void appendQuoted(std::string_view value);
    std::string text_;
    std::vector<bool> hasItems_;  // one entry per open object or array: something was written in it
    bool afterKey_ = false;
};

}  // namespace scenes
