// Measured surge front of the dam-break experiment reported by Koshizuka & Oka (1996), "Moving-particle
// semi-implicit method for fragmentation of incompressible fluid", Nucl. Sci. Eng. 123, 421-434.
// The same numbers as demos/data/dam_break_koshizuka_oka_1996.csv, embedded so nothing reads files at run time.
#pragma once

namespace scenes {

/// One tabulated point: T = t sqrt(2 g / L) (dimensionless time), Z = z / L (front distance from the
/// left wall over the column width L). Water column of width L and height 2L, released at t = 0.
struct FrontSample {
    double T;
    double Z;
};

inline constexpr FrontSample kKoshizukaOka1996Front[] = {
    {0.000, 1.000}, {0.381, 1.111}, {0.769, 1.252}, {1.153, 1.505}, {1.537, 1.892},
    {1.935, 2.241}, {2.323, 2.615}, {2.719, 3.003}, {3.096, 3.624},
};

inline constexpr int kKoshizukaOka1996FrontCount =
    static_cast<int>(sizeof(kKoshizukaOka1996Front) / sizeof(kKoshizukaOka1996Front[0]));

}  // namespace scenes
