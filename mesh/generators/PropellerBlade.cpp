#include "PropellerBlade.hpp"

#include "MessageText.hpp"
#include "MonotoneCubic.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <string>

namespace freerun::mesh {

namespace {

constexpr double pi = std::numbers::pi;

[[noreturn]] void fail(const std::string& what) {
    throw MeshError("propeller: " + what);
}

std::string rowText(std::size_t i, double rR) {
    return "blade table row " + std::to_string(i + 1) + " (r/R " + numberText(rR) + ")";
}

bool closesAtTip(const BladeSpec& s) {
    return s.rows.back().rR == 1.0 && s.rows.back().cD == 0.0;
}

/// The chord is interpolated as c / sqrt(1 - r/R) when the table closes at the tip, so the
/// outline rounds off as an ellipse does; the tip row's value of that ratio is extrapolated
/// linearly from the two rows before it.
std::vector<double> chordColumn(const BladeSpec& s, std::vector<double>& xs) {
    std::vector<double> ys;
    const bool tip = closesAtTip(s);
    for (const BladeRow& r : s.rows) {
        xs.push_back(r.rR);
        ys.push_back(tip && r.rR < 1 ? r.cD / std::sqrt(1 - r.rR) : r.cD);
    }
    if (tip) {
        const std::size_t n = ys.size();
        const double slope = (ys[n - 2] - ys[n - 3]) / (xs[n - 2] - xs[n - 3]);
        ys[n - 1] = ys[n - 2] + slope * (xs[n - 1] - xs[n - 2]);
    }
    return ys;
}

} // namespace

void validate(const BladeSpec& s) {
    if (!(std::isfinite(s.diameter) && s.diameter > 0))
        fail("diameter " + numberText(s.diameter) + " m: expected a positive length");
    if (s.blades < 2 || s.blades > 12)
        fail("blades " + std::to_string(s.blades) + ": expected 2 to 12");
    if (!(std::isfinite(s.hubRatio) && s.hubRatio > 0 && s.hubRatio < 1))
        fail("hub ratio " + numberText(s.hubRatio) + ": expected a hub diameter / D in (0, 1)");
    if (s.rows.size() < 3)
        fail("blade table: " + std::to_string(s.rows.size()) + " rows, expected at least 3");
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        const BladeRow& r = s.rows[i];
        const std::string at = rowText(i, r.rR);
        auto fail = [&](const std::string& what) { throw BladeRowError("propeller: " + what, i); };
        for (double v : {r.rR, r.cD, r.PD, r.tc, r.fc, r.skewDeg, r.rakeD})
            if (!std::isfinite(v)) fail(at + ": a value is not a finite number");
        if (i > 0 && !(r.rR > s.rows[i - 1].rR))
            fail(at + ": r/R must increase, the row before has " + numberText(s.rows[i - 1].rR));
        if (r.rR > 1) fail(at + ": r/R above 1 (the tip)");
        const bool tipRow = i + 1 == s.rows.size() && r.rR == 1.0;
        if (!(r.cD > 0) && !(tipRow && r.cD == 0))
            fail(at + ": chord c/D " + numberText(r.cD) +
                 ", expected > 0 (0 only in a last row at r/R = 1)");
        if (!(r.PD > 0)) fail(at + ": pitch P/D " + numberText(r.PD) + ", expected > 0");
        if (!(r.tc > 0 && r.tc < 0.5))
            fail(at + ": thickness t/c " + numberText(r.tc) + ", expected in (0, 0.5)");
        if (!(std::abs(r.fc) < 0.2))
            fail(at + ": camber f/c " + numberText(r.fc) + ", expected |f/c| < 0.2");
        if (!(std::abs(r.skewDeg) < 90))
            fail(at + ": skew " + numberText(r.skewDeg) + " deg, expected |skew| < 90");
    }
    if (s.rows.front().rR > 1.5 * s.hubRatio)
        throw BladeRowError("propeller: " + rowText(0, s.rows.front().rR) +
                                ": the table must start at the hub (hub ratio " +
                                numberText(s.hubRatio) + "), not above 1.5 times it",
                            0);
    if (s.rows.back().rR <= s.hubRatio)
        throw BladeRowError("propeller: blade table: the last r/R " + numberText(s.rows.back().rR) +
                                " is not outside the hub (hub ratio " + numberText(s.hubRatio) +
                                ")",
                            s.rows.size() - 1);
}

BladeRow bladeRowAt(const BladeSpec& s, double rR) {
    std::vector<double> xs;
    const std::vector<double> chord = chordColumn(s, xs);
    auto column = [&](double BladeRow::*m) {
        std::vector<double> ys;
        for (const BladeRow& r : s.rows) ys.push_back(r.*m);
        return monotoneCubic(xs, ys, rR);
    };
    BladeRow out;
    out.rR = rR;
    if (rR <= xs.front())
        out.cD = s.rows.front().cD;
    else if (closesAtTip(s))
        out.cD = monotoneCubic(xs, chord, rR) * std::sqrt(1 - rR);
    else
        out.cD = monotoneCubic(xs, chord, rR);
    out.PD = column(&BladeRow::PD);
    out.tc = column(&BladeRow::tc);
    out.fc = column(&BladeRow::fc);
    out.skewDeg = column(&BladeRow::skewDeg);
    out.rakeD = column(&BladeRow::rakeD);
    return out;
}

double expandedAreaRatio(const BladeSpec& s) {
    const double a = s.hubRatio, b = s.rows.back().rR;
    constexpr int n = 2000; // even
    const double h = (b - a) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * bladeRowAt(s, a + i * h).cD;
    }
    // Z * integral of (c/D) D d(r/R) R / (pi R^2) = Z * integral (c/D) d(r/R) * 2 / pi
    return s.blades * (sum * h / 3) * 2 / pi;
}

BladeSections bladeSections(const BladeSpec& spec, int sections, int chordPoints) {
    validate(spec);
    if (sections < 5) fail("at least 5 blade sections");
    const double R = 0.5 * spec.diameter;
    const double r0 = 0.9 * spec.hubRatio;
    const double r1 = closesAtTip(spec) ? spec.rows.back().rR - 0.005 : spec.rows.back().rR;
    std::vector<double> rr;
    for (int k = 0; k < sections; ++k)
        rr.push_back(r0 + (r1 - r0) * 0.5 * (1 - std::cos(pi * k / (sections - 1))));
    // the station nearest to 0.7 R becomes 0.7 R (not an end: 0.7 is inside (r0, r1))
    std::size_t at07 = 1;
    for (std::size_t k = 1; k + 1 < rr.size(); ++k)
        if (std::abs(rr[k] - 0.7) < std::abs(rr[at07] - 0.7)) at07 = k;
    rr[at07] = 0.7;

    BladeSections out;
    out.at07 = at07;
    const double hand = spec.rightHanded ? 1.0 : -1.0;
    for (std::size_t k = 0; k < rr.size(); ++k) {
        const BladeRow row = bladeRowAt(spec, rr[k]);
        const double r = rr[k] * R, c = row.cD * spec.diameter;
        const double phi = std::atan(row.PD * spec.diameter / (2 * pi * r));
        const double skew = row.skewDeg * pi / 180;
        const double thetaM = -skew, xM = -row.rakeD * spec.diameter - r * skew * std::tan(phi);
        const SectionOutline o = bladeSectionOutline(spec, row, chordPoints);
        auto place = [&](double u, double y) {
            const double s = (0.5 - u) * c;
            const double dxi = s * std::cos(phi) - y * c * std::sin(phi);
            const double x = xM + s * std::sin(phi) + y * c * std::cos(phi);
            const double theta = thetaM + dxi / r; // wrapped onto the cylinder of radius r
            return Vec3(x, r * std::cos(theta), hand * r * std::sin(theta));
        };
        std::vector<Vec3> back, face;
        for (std::size_t i = 0; i < o.x.size(); ++i) {
            back.push_back(place(o.x[i], o.back[i]));
            face.push_back(place(o.x[i], o.face[i]));
        }
        out.radius.push_back(r);
        out.back.push_back(std::move(back));
        out.face.push_back(std::move(face));
    }
    return out;
}

SectionMeasure measureSection(const std::vector<Vec3>& back, const std::vector<Vec3>& face) {
    const Vec3 le = back.front(), te = 0.5 * (back.back() + face.back());
    const double r = 0.5 * (std::hypot(le.y(), le.z()) + std::hypot(te.y(), te.z()));
    const double dTheta = std::atan2(le.z(), le.y()) - std::atan2(te.z(), te.y());
    const double dXi = std::abs(r * dTheta), dX = le.x() - te.x();
    return {r, std::hypot(dXi, dX), 2 * pi * r * dX / dXi};
}

// Wageningen B-series dimensions (Kuiper 1992, MARIN publication 92-001; Oosterveld & van
// Oossanen 1975, Int. Shipbuilding Progress 22, table 1), at r/R = 0.2, 0.3, ..., 0.9, 1:
// chord c Z / (D AE/A0) for Z >= 4 and for Z = 3, the leading edge's distance from the
// generator line a/c for Z >= 4 and for Z = 3, and t/D = A - B Z. For Z = 4 the pitch is
// reduced towards the root (P(r)/P). Transcriptions cross-checked in docs/propellers.md.
namespace bseries {
const std::vector<double> rR{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
const std::vector<double> chord4{1.662, 1.882, 2.050, 2.152, 2.187, 2.144, 1.970, 1.582, 0};
const std::vector<double> chord3{1.633, 1.832, 2.000, 2.120, 2.186, 2.168, 2.127, 1.657, 0};
const std::vector<double> lead4{0.617, 0.613, 0.601, 0.586, 0.561, 0.524, 0.463, 0.351};
const std::vector<double> lead3{0.616, 0.611, 0.599, 0.583, 0.558, 0.526, 0.481, 0.400};
const std::vector<double> A{0.0526, 0.0464, 0.0402, 0.0340, 0.0278, 0.0216, 0.0154, 0.0092, 0.0030};
const std::vector<double> B{0.0040, 0.0035, 0.0030, 0.0025, 0.0020, 0.0015, 0.0010, 0.0005, 0};
const std::vector<double> pitch4{0.822, 0.887, 0.950, 0.992, 1, 1, 1, 1, 1};
constexpr double rakeDeg = 15;
// The series' section ordinates (Oosterveld & van Oossanen 1975, tables 2 and 3): at the
// coordinate P (0 at the largest thickness, +1 at the leading edge, -1 at the trailing
// edge) the face lies V1 t above the pitch line and the back (V1 + V2) t, for r/R = kVR;
// P maps to x/c = b (1 - P) on the leading-edge side and b + (1 - b)(-P) on the trailing-
// edge side, b = b_r/c_r the position of the largest thickness.
const double kP[20] = {-1,  -0.95, -0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.2, 0,
                       0.2, 0.4,   0.5,  0.6,  0.7,  0.8,  0.85, 0.9,  0.95, 1};
const double kVR[13] = {0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1};
const double kV1[13][20] = {
    {0.3,    0.2824, 0.265,  0.23,  0.195, 0.161, 0.128, 0.0955, 0.0365, 0,
     0.0096, 0.0384, 0.0615, 0.092, 0.132, 0.187, 0.223, 0.2642, 0.315,  0.386}, // r/R 0.15
    {0.2826, 0.263,  0.24,  0.1967, 0.157, 0.1207, 0.088, 0.0592, 0.0172, 0,
     0.0049, 0.0304, 0.052, 0.0804, 0.118, 0.1685, 0.2,   0.2353, 0.2821, 0.356}, // r/R 0.2
    {0.2598, 0.2372, 0.2115, 0.1651, 0.1246, 0.0899, 0.0579, 0.035,  0.0084, 0,
     0.0031, 0.0224, 0.0417, 0.0669, 0.1008, 0.1465, 0.1747, 0.2068, 0.2513, 0.3256}, // r/R 0.25
    {0.2306, 0.204,  0.179, 0.1333, 0.0943, 0.0623, 0.0376, 0.0202, 0.0033, 0,
     0.0027, 0.0148, 0.03,  0.0503, 0.079,  0.1191, 0.1445, 0.176,  0.2186, 0.2923}, // r/R 0.3
    {0.1467, 0.12,   0.0972, 0.063,  0.0395, 0.0214, 0.0116, 0.0044, 0,      0,
     0,      0.0033, 0.009,  0.0189, 0.0357, 0.0637, 0.0833, 0.1088, 0.1467, 0.2181}, // r/R 0.4
    {0.0522, 0.042, 0.033,  0.019,  0.01,   0.004,  0.0012, 0,    0,      0,
     0,      0,     0.0008, 0.0034, 0.0085, 0.0211, 0.0328, 0.05, 0.0778, 0.1278}, // r/R 0.5
    {0, 0, 0, 0, 0, 0,      0,      0,      0,      0,
     0, 0, 0, 0, 0, 0.0006, 0.0022, 0.0067, 0.0169, 0.0382},      // r/R 0.6
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 0.7
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 0.8
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 0.85
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 0.9
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 0.95
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, // r/R 1
};
const double kV2[13][20] = {
    {0,     0.054,  0.1325, 0.287,  0.428,  0.5585, 0.677,  0.7805, 0.936, 1,
     0.976, 0.8825, 0.8055, 0.7105, 0.5995, 0.452,  0.3665, 0.26,   0.13,  0}, // r/R 0.15
    {0,     0.064,  0.1455, 0.306,  0.4535, 0.5842, 0.6995, 0.7984, 0.9446, 1,
     0.975, 0.8875, 0.817,  0.7277, 0.619,  0.4777, 0.3905, 0.284,  0.156,  0}, // r/R 0.2
    {0,      0.0725, 0.1567, 0.3228, 0.474,  0.605,  0.7184, 0.8139, 0.9519, 1,
     0.9751, 0.8899, 0.8259, 0.7415, 0.6359, 0.4982, 0.4108, 0.3042, 0.1758, 0}, // r/R 0.25
    {0,     0.08,  0.167,  0.336, 0.4885, 0.6195, 0.7335, 0.8265, 0.9583, 1,
     0.975, 0.892, 0.8315, 0.752, 0.6505, 0.513,  0.4265, 0.3197, 0.189,  0}, // r/R 0.3
    {0,      0.0905, 0.181,  0.35,   0.504, 0.6353, 0.7525, 0.8415, 0.9645, 1,
     0.9725, 0.8933, 0.8345, 0.7593, 0.659, 0.522,  0.4335, 0.3235, 0.1935, 0}, // r/R 0.4
    {0,     0.095, 0.1865, 0.3569, 0.514, 0.6439, 0.758,  0.8456, 0.9639, 1,
     0.971, 0.888, 0.8275, 0.7478, 0.643, 0.5039, 0.4135, 0.3056, 0.175,  0}, // r/R 0.5
    {0,     0.0965, 0.1885, 0.3585, 0.511, 0.6415, 0.753,  0.8426, 0.9613, 1,
     0.969, 0.879,  0.809,  0.72,   0.606, 0.462,  0.3775, 0.272,  0.1485, 0}, // r/R 0.6
    {0,      0.0975, 0.19,  0.36,  0.51,   0.64,  0.75, 0.84,   0.96,  1,
     0.9675, 0.866,  0.785, 0.684, 0.5615, 0.414, 0.33, 0.2337, 0.124, 0}, // r/R 0.7
    {0,      0.0975, 0.19,   0.36,   0.51,   0.64,   0.75,   0.84,   0.96,  1,
     0.9635, 0.852,  0.7635, 0.6545, 0.5265, 0.3765, 0.2925, 0.2028, 0.105, 0}, // r/R 0.8
    {0,      0.0975, 0.19,  0.36,   0.51,  0.64,  0.75,  0.84,  0.96, 1,
     0.9615, 0.845,  0.755, 0.6455, 0.516, 0.366, 0.283, 0.195, 0.1,  0}, // r/R 0.85
    {0,    0.0975, 0.19, 0.36, 0.51, 0.64, 0.75,   0.84, 0.96,   1,
     0.96, 0.84,   0.75, 0.64, 0.51, 0.36, 0.2775, 0.19, 0.0975, 0}, // r/R 0.9
    {0,    0.0975, 0.19, 0.36, 0.51, 0.64, 0.75,   0.84, 0.96,   1,
     0.96, 0.84,   0.75, 0.64, 0.51, 0.36, 0.2775, 0.19, 0.0975, 0}, // r/R 0.95
    {0,    0.0975, 0.19, 0.36, 0.51, 0.64, 0.75,   0.84, 0.96,   1,
     0.96, 0.84,   0.75, 0.64, 0.51, 0.36, 0.2775, 0.19, 0.0975, 0}, // r/R 1
};
const std::vector<double> thickest4{0.350, 0.350, 0.351, 0.355, 0.389, 0.443, 0.479, 0.500};
const std::vector<double> thickest3{0.350, 0.350, 0.350, 0.355, 0.389, 0.442, 0.478, 0.500};

/// The camber of the NACA a = 0.8 mean line that has the zero-lift angle of the series'
/// section at table radius rR (thin-aerofoil theory, relative to the pitch line): the
/// series' mean line is y_c / t = V1 + V2 / 2 (zero t_e), so f/c = (t/c) zeta_B / zeta_a08
/// with zeta the zero-lift angles of that mean line and of the unit a = 0.8 line. Where the
/// face is flat and the back parabolic (V1 = 0, V2 = 1 - P^2, from 0.9 R), that is
/// f/c = 1.0273 t/(2c); where the face is raised at the edges (V1 > 0, inside 0.7 R) the
/// equivalent camber is less.
double equivalentCamber(double rR, double thickest, double tc) {
    std::size_t row = 0;
    while (std::abs(kVR[row] - rR) > 1e-9) ++row; // the table radii are rows of kVR
    std::vector<double> xs, ys;
    for (int j = 19; j >= 0; --j) { // P from +1 (leading edge) to -1: x increasing
        const double P = kP[j];
        xs.push_back(P >= 0 ? thickest * (1 - P) : thickest + (1 - thickest) * (-P));
        ys.push_back(kV1[row][j] + 0.5 * kV2[row][j]);
    }
    const double zetaB = zeroLiftAngle([&](double x) { return monotoneCubic(xs, ys, x); });
    static const double zetaA08 =
        zeroLiftAngle([](double x) { return camber(MeanLine::a08, x, 1.0); });
    return tc * zetaB / zetaA08;
}

/// The series' section at r/R = rR, largest thickness t/c = tc, `thickest` the chord fraction
/// of its largest thickness (tables 2 and 3 of Oosterveld & van Oossanen, linear in r/R).
SectionOutline ownSection(double rR, double tc, double thickest, int nPoints) {
    if (nPoints < 4) fail("blade section: at least 4 chordwise intervals");
    std::size_t row = 0;
    while (row + 2 < std::size(kVR) && kVR[row + 1] < rR) ++row;
    const double w = std::clamp((rR - kVR[row]) / (kVR[row + 1] - kVR[row]), 0.0, 1.0);
    const std::vector<double> P(std::begin(kP), std::end(kP));
    std::vector<double> v1(20), v2(20);
    for (int j = 0; j < 20; ++j) {
        v1[j] = (1 - w) * kV1[row][j] + w * kV1[row + 1][j];
        v2[j] = (1 - w) * kV2[row][j] + w * kV2[row + 1][j];
    }
    SectionOutline s;
    for (int i = 0; i <= nPoints; ++i) {
        const double x = 0.5 * (1 - std::cos(pi * i / nPoints));
        const double p = x <= thickest ? 1 - x / thickest : -(x - thickest) / (1 - thickest);
        const double face = tc * monotoneCubic(P, v1, p);
        s.x.push_back(x);
        s.face.push_back(face);
        s.back.push_back(face + tc * monotoneCubic(P, v2, p));
    }
    return s;
}
} // namespace bseries

SectionOutline bladeSectionOutline(const BladeSpec& spec, const BladeRow& row, int chordPoints) {
    if (!spec.seriesOrdinates)
        return sectionOutline(spec.thickness, spec.meanLine, row.tc, row.fc, chordPoints);
    const std::vector<double>& thickest =
        spec.blades == 3 ? bseries::thickest3 : bseries::thickest4;
    const std::vector<double> rR(bseries::rR.begin(), bseries::rR.end() - 1);
    return bseries::ownSection(row.rR, row.tc, monotoneCubic(rR, thickest, row.rR), chordPoints);
}

BladeSpec bSeriesBlade(double diameter, int blades, double pitchRatio, double areaRatio,
                       double hubRatio) {
    using namespace bseries;
    if (blades < 2 || blades > 7)
        fail("B-series: blades " + std::to_string(blades) + ", the series has 2 to 7");
    if (!(pitchRatio >= 0.5 && pitchRatio <= 1.4))
        fail("B-series: pitch ratio P/D " + numberText(pitchRatio) +
             ", the series covers 0.5 to 1.4");
    if (!(areaRatio >= 0.3 && areaRatio <= 1.05))
        fail("B-series: expanded area ratio AE/A0 " + numberText(areaRatio) +
             ", the series covers 0.3 to 1.05");
    if (!(hubRatio >= 0.1 && hubRatio <= 0.3))
        fail("B-series: hub ratio " + numberText(hubRatio) +
             ", expected 0.1 to 0.3 (the series' is 0.167, 0.18 for 3 blades)");
    BladeSpec s;
    s.diameter = diameter;
    s.blades = blades;
    s.hubRatio = hubRatio;
    s.thickness = ThicknessForm::naca66;
    s.meanLine = MeanLine::a08;
    const std::vector<double>& K = blades == 3 ? chord3 : chord4;
    const std::vector<double>& lead = blades == 3 ? lead3 : lead4;
    for (std::size_t i = 0; i < rR.size(); ++i) {
        BladeRow row;
        row.rR = rR[i];
        row.cD = K[i] * areaRatio / blades;
        row.PD = pitchRatio * (blades == 4 ? pitch4[i] : 1.0);
        row.rakeD = 0.5 * rR[i] * std::tan(rakeDeg * pi / 180); // generator line from the axis
        s.rows.push_back(row);
    }
    // the chords integrate to AE/A0 to 0.1 % (Z >= 4, hub 0.167; 0.5 % for Z = 3, hub 0.18):
    // scale them so that the blade has exactly the AE/A0 asked for
    const double scale = areaRatio / expandedAreaRatio(s);
    for (BladeRow& row : s.rows) row.cD *= scale;
    const std::size_t n = rR.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        BladeRow& row = s.rows[i];
        row.tc = (A[i] - B[i] * blades) / row.cD;
        row.fc = equivalentCamber(rR[i], (blades == 3 ? thickest3 : thickest4)[i], row.tc);
        // the mid-chord lies (1/2 - a/c) c behind the generator line along the nose-tail
        // line: an angle (1/2 - a/c) c cos(phi) / r about the axis
        const double r = 0.5 * rR[i] * diameter, c = row.cD * diameter;
        const double phi = std::atan(row.PD * diameter / (2 * pi * r));
        row.skewDeg = (0.5 - lead[i]) * c * std::cos(phi) / r * 180 / pi;
    }
    // at the tip (c = 0) t/c, f/c and the skew are extrapolated linearly from 0.8 and 0.9 R
    BladeRow& tip = s.rows[n - 1];
    const BladeRow &a = s.rows[n - 3], &b = s.rows[n - 2];
    auto extrapolate = [&](double BladeRow::*m) {
        return b.*m + (b.*m - a.*m) * (tip.rR - b.rR) / (b.rR - a.rR);
    };
    tip.tc = extrapolate(&BladeRow::tc);
    tip.fc = extrapolate(&BladeRow::fc);
    tip.skewDeg = extrapolate(&BladeRow::skewDeg);
    validate(s);
    return s;
}

} // namespace freerun::mesh
