// Error reporting of the public API. No exception crosses it (games often build with -fno-exceptions):
// every call that can fail returns a Status, or a Result carrying a value and a Status.
#pragma once

#include <string>
#include <utility>

namespace fluid {

/// Outcome of a call: ok, or an error whose message names the offending field and value.
class Status {
public:
    /// The successful outcome.
    static Status ok() { return Status(); }
    /// A failure with a human-readable message, e.g. "WorldDef.particleSpacing must be > 0 (got -1)".
    static Status error(std::string message) { return Status(std::move(message)); }

    bool isOk() const { return !failed_; }
    explicit operator bool() const { return !failed_; }
    const std::string& message() const { return message_; }

private:
    Status() = default;
    explicit Status(std::string message) : failed_(true), message_(std::move(message)) {}
    bool failed_ = false;
    std::string message_;
};

/// A value together with the Status of the call that produced it; the value is meaningful only if ok.
template <class T>
struct Result {
    T value{};
    Status status = Status::ok();

    bool isOk() const { return status.isOk(); }
    explicit operator bool() const { return status.isOk(); }
};

}  // namespace fluid
