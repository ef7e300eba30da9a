#pragma once
// The geometry of a propeller's blades from a radial table, the way propeller drawings give
// it (docs/propellers.md, "Geometry"): at each radius r/R the chord c/D, the pitch P/D, the
// section's thickness t/c and camber f/c, the skew angle (deg) and the rake (rake/D), with a
// thickness form and a mean line (BladeSection.hpp); or the outline of a Wageningen
// B-series propeller from its published tables.
//
// Frame: the propeller axis is +x, the direction of thrust; the blades turn about +x by the
// right-hand rule (a right-handed propeller turns clockwise seen from behind, looking
// forward along +x, which is positive rotation about +x; a left-handed one is the mirror
// image). Blade 0's generator line is along +y; blade k is turned by 2 pi k / Z.
//
// A section at radius r lies on the cylinder of radius r. Unwrapped (xi = r theta along the
// circumference, theta in the sense of rotation, and x), its nose-tail line makes the pitch
// angle phi = atan(P / (2 pi r)) with the xi axis, the leading edge ahead (larger xi and x).
// The mid-chord point is at theta_m = -skew (skew back, against the rotation) and
// x_m = -rake - r skew tan(phi): rake is positive aft, and skewing moves the section along
// its pitch helix (skew-induced rake). A point at chord fraction u (0 at the leading edge)
// and ordinate y (positive towards the back) is at
//     xi = r theta_m + (1/2 - u) c cos(phi) - y sin(phi),
//     x  = x_m       + (1/2 - u) c sin(phi) + y cos(phi),
// and in 3D (x, r cos(xi/r), r sin(xi/r)).

#include "../Mesh.hpp"
#include "BladeSection.hpp"

#include <vector>

namespace freerun::mesh {

/// One radius of a blade table. All ratios are to the diameter D or to the chord c.
struct BladeRow {
    double rR = 0;      ///< r/R
    double cD = 0;      ///< chord c/D
    double PD = 0;      ///< pitch P/D
    double tc = 0;      ///< largest thickness of the section t/c
    double fc = 0;      ///< largest camber f/c
    double skewDeg = 0; ///< skew angle of the mid-chord, deg, positive against the rotation
    double rakeD = 0;   ///< rake / D, positive aft (along -x)
};

struct BladeSpec {
    double diameter = 0; ///< m
    int blades = 0;      ///< Z
    double hubRatio = 0; ///< hub diameter / D
    bool rightHanded = true;
    std::vector<BladeRow> rows; ///< r/R increasing from at most the hub ratio to at most 1
    ThicknessForm thickness = ThicknessForm::naca66;
    MeanLine meanLine = MeanLine::a08;
    /// A Wageningen B-series blade lofted through the series' own section ordinates (V1, V2:
    /// flat face and parabolic back outside 0.6 R, sharp edges) instead of `thickness` on
    /// `meanLine` with the equivalent camber f/c (bSeriesBlade).
    bool seriesOrdinates = false;
};

/// A blade table row that cannot be used: `row` is its 0-based index, so a deck reader can
/// point at the row's line.
class BladeRowError : public MeshError {
public:
    BladeRowError(const std::string& what, std::size_t row) : MeshError(what), row(row) {}
    std::size_t row;
};

/// Checks a blade: D > 0, 2 <= Z <= 12, 0 < hub ratio < 1, at least 3 rows, r/R strictly
/// increasing up to at most 1, the first row at most 1.5 times the hub ratio (the columns
/// are held at its values down to the hub) and the last outside the hub, c/D > 0 (0 allowed only in
/// a last row at r/R = 1, an outline closed at the tip), P/D > 0, 0 < t/c < 0.5, |f/c| < 0.2,
/// |skew| < 90 deg, every value finite. Throws MeshError naming the row (1-based), the column and
/// what was expected.
void validate(const BladeSpec& spec);

/// The row at radius rR, each column interpolated by a monotone cubic between the rows and
/// held at the first row's values below it. When the table closes at the tip (last row at
/// r/R = 1 with c = 0), the chord is interpolated as c / sqrt(1 - r/R), the elliptic tip.
BladeRow bladeRowAt(const BladeSpec& spec, double rR);

/// Expanded area ratio AE/A0 = Z * integral of c dr over [hub, tip] / (pi R^2) of the
/// table's interpolated chords (2000-interval Simpson rule).
double expandedAreaRatio(const BladeSpec& spec);

/// A Wageningen B-series blade (Z blades, P/D, AE/A0, hub ratio) with NACA 66 (TMB
/// modified) sections on the a = 0.8 mean line: the chords, thicknesses (t/D = A - B Z) and
/// leading-edge positions of Kuiper (1992) at r/R = 0.2, 0.3, ..., 1 (the tip closing as an
/// ellipse), rake 15 deg aft from the axis, constant pitch except the series' reduction
/// towards the root for Z = 4, the skew that puts the leading edge where the series has it,
/// and at each radius the a = 0.8 camber with the zero-lift angle of the series' own section
/// there (its ordinates V1, V2; f/c = 1.0273 t/(2c) where the face is flat and the back
/// parabolic, less inside 0.7 R where the face is raised at the edges). The chord column is
/// scaled so that expandedAreaRatio equals AE/A0 (the scale differs from 1 by 0.1 % for
/// Z >= 4 with the series' hub). Throws MeshError
/// outside the series: Z in 2..7, P/D in 0.5..1.4, AE/A0 in 0.3..1.05, hub ratio 0.1..0.3.
BladeSpec bSeriesBlade(double diameter, int blades, double pitchRatio, double areaRatio,
                       double hubRatio);

/// The section of `spec` at `row` (its r/R, t/c, f/c) with `chordPoints` + 1 stations: the
/// B-series' own ordinates when spec.seriesOrdinates (the face V1 t and the back (V1 + V2) t
/// above the pitch line, interpolated linearly in r/R between the series' radii and by a
/// monotone cubic along the chord), otherwise sectionOutline of its thickness form and mean
/// line.
SectionOutline bladeSectionOutline(const BladeSpec& spec, const BladeRow& row, int chordPoints);

/// The sections of one blade (blade 0) from just inside the hub (0.9 of its radius) to the
/// tip (the last row, less 0.5 % of R when the table closes at the tip), at `sections`
/// radii clustered towards both ends, 0.7 R among them, each on its cylinder. Each
/// section's back and face run from the leading edge to the trailing edge at `chordPoints`
/// + 1 stations.
struct BladeSections {
    std::vector<double> radius; ///< m
    std::vector<std::vector<Vec3>> back, face;
    std::size_t at07 = 0; ///< index of the section at 0.7 R
};
BladeSections bladeSections(const BladeSpec& spec, int sections = 25, int chordPoints = 40);

/// Chord (m) and pitch (m) measured from a section's 3D points: the leading edge, the
/// middle of the trailing edge, unwrapped onto the cylinder through them.
struct SectionMeasure {
    double radius, chord, pitch;
};
SectionMeasure measureSection(const std::vector<Vec3>& back, const std::vector<Vec3>& face);

} // namespace freerun::mesh
