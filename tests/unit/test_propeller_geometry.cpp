// Propeller blade geometry (mesh/generators/BladeSection, PropellerBlade): the section
// shapes against their published values, and the 3D blade measured back against its inputs
// (docs/propellers.md, "Verification").
#include "../TestFiles.hpp"
#include "mesh/generators/BladeSection.hpp"
#include "mesh/generators/PropellerBlade.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace freerun::mesh;

namespace {

/// The largest value of f on [0, 1] and where it is, by sampling at 1e-4.
std::pair<double, double> peak(auto f) {
    double best = -1e300, at = 0;
    for (int i = 0; i <= 10000; ++i)
        if (const double v = f(i * 1e-4); v > best) best = v, at = i * 1e-4;
    return {best, at};
}

} // namespace

TEST(BladeSection, Naca4ThicknessIsTheFormulaOfAbbottAndVonDoenhoff) {
    // NACA 0012: largest half-thickness 0.06 at x = 0.30, trailing edge 0.0105 t
    const auto [top, at] =
        peak([](double x) { return halfThickness(ThicknessForm::naca4, x, 0.12); });
    EXPECT_NEAR(top, 0.06, 0.06 * 5e-4); // t/2 to 0.03 %
    EXPECT_NEAR(at, 0.30, 0.005);
    EXPECT_NEAR(halfThickness(ThicknessForm::naca4, 1.0, 0.12), 0.0105 * 0.12, 1e-12);
    // the leading-edge radius 1.1019 t^2: y_t^2 / (2 x) -> r_LE as x -> 0
    const double x = 1e-7, y = halfThickness(ThicknessForm::naca4, x, 0.12);
    EXPECT_NEAR(y * y / (2 * x), 1.1019 * 0.12 * 0.12, 1e-3 * 0.0159);
}

TEST(BladeSection, Naca66IsBrockettsModifiedForm) {
    const double tc = 0.1;
    const auto [top, at] =
        peak([&](double x) { return halfThickness(ThicknessForm::naca66, x, tc); });
    EXPECT_NEAR(top, 0.5 * tc, 1e-12);
    EXPECT_NEAR(at, 0.45, 1e-4);
    // tabulated stations (Brockett 1966) and the open trailing edge, 6.66 % of t
    EXPECT_NEAR(halfThickness(ThicknessForm::naca66, 0.2, tc), 0.5 * 0.8 * tc, 1e-12);
    EXPECT_NEAR(halfThickness(ThicknessForm::naca66, 0.9, tc), 0.5 * 0.3754 * tc, 1e-12);
    EXPECT_NEAR(halfThickness(ThicknessForm::naca66, 1.0, tc), 0.5 * 0.0666 * tc, 1e-12);
    // the round nose: radius 0.448 (t/c)^2 to 1 % close to the leading edge
    const double x = 1e-6, y = halfThickness(ThicknessForm::naca66, x, tc);
    EXPECT_NEAR(y * y / (2 * x), 0.448 * tc * tc, 0.01 * 0.448 * tc * tc);
}

TEST(BladeSection, A08MeanLineIsTheNacaTable) {
    // Abbott & von Doenhoff, appendix II, a = 0.8 at c_li = 1 (y % of c): largest camber
    // 0.0679434 at x = 0.515; scaled to f/c = 0.0679434 it is the table itself
    const double f = 0.0679434;
    const auto [top, at] = peak([&](double x) { return camber(MeanLine::a08, x, f); });
    EXPECT_NEAR(top, f, 1e-9);
    EXPECT_NEAR(at, 0.5153, 5e-4);
    const double table[][2] = {
        {0.05, 1.8408}, {0.2, 4.7480}, {0.5, 6.7896}, {0.8, 4.7713}, {0.95, 1.1626}};
    for (const auto& [x, y] : table) EXPECT_NEAR(100 * camber(MeanLine::a08, x, f), y, 1e-4) << x;
    EXPECT_NEAR(camber(MeanLine::a08, 0.0, f), 0.0, 1e-15);
    EXPECT_NEAR(camber(MeanLine::a08, 1.0, f), 0.0, 1e-15);
}

TEST(BladeSection, NamesAndBadNames) {
    EXPECT_EQ(thicknessFormFromName("naca66"), ThicknessForm::naca66);
    EXPECT_EQ(meanLineFromName("a08"), MeanLine::a08);
    EXPECT_THROW(thicknessFormFromName("naca16"), MeshError);
    EXPECT_THROW(meanLineFromName("a10"), MeshError);
}

TEST(PropellerBlade, BSeriesChordsIntegrateToTheirAreaRatio) {
    // the series' own chord column, from the series' hub (0.167), gives AE/A0 to 0.5 %: the
    // scale bSeriesBlade applies stays within that
    const BladeSpec b = bSeriesBlade(0.25, 4, 1.0, 0.70, 0.167);
    EXPECT_NEAR(b.rows[5].cD, 2.144 * 0.70 / 4, 0.005 * 2.144 * 0.70 / 4);
    EXPECT_NEAR(expandedAreaRatio(b), 0.70, 1e-9);
    // pitch reduced at the root for 4 blades; t/D = A - B Z at 0.7 R
    EXPECT_NEAR(b.rows[0].PD, 0.822, 1e-12);
    EXPECT_NEAR(b.rows[5].tc * b.rows[5].cD, 0.0216 - 0.0015 * 4, 1e-12);
    // camber: at 0.9 R the series' section is flat-faced with a parabolic back (V1 = 0,
    // V2 = 1 - P^2, b/c = 0.5), whose zero-lift angle -t/c the a = 0.8 line has at
    // f/c = 1.0273 t/(2c); at 0.2 R the raised face edges (V1 > 0) leave less than half that
    EXPECT_NEAR(b.rows[7].fc, 1.0273 * 0.5 * b.rows[7].tc, 0.005 * 0.5 * b.rows[7].tc);
    EXPECT_LT(b.rows[0].fc, 0.5 * 0.5 * b.rows[0].tc);
    EXPECT_GT(b.rows[0].fc, 0.0);
}

TEST(PropellerBlade, GeneratedBladeMeasuresAsItsInputs) {
    for (const bool right : {true, false}) {
        BladeSpec b = bSeriesBlade(0.25, 4, 1.0, 0.70, 0.167);
        b.rightHanded = right;
        const BladeSections s = bladeSections(b, 41, 60);
        // pitch and chord at 0.7 R measured from the 3D points (leading edge, trailing edge)
        const SectionMeasure m = measureSection(s.back[s.at07], s.face[s.at07]);
        const BladeRow in = bladeRowAt(b, 0.7);
        // (the middle of the trailing edge is inside the cylinder by its thickness^2 / (8 r))
        EXPECT_NEAR(m.radius, 0.7 * 0.125, 1e-7);
        EXPECT_NEAR(m.chord, in.cD * 0.25, 0.005 * in.cD * 0.25);
        EXPECT_NEAR(m.pitch, in.PD * 0.25, 0.005 * in.PD * 0.25);
        // expanded area ratio from the measured chords of the sections outside the hub,
        // trapezoidal in r from the hub
        const double R = 0.125, rh = 0.167 * R;
        double area = 0;
        std::vector<SectionMeasure> ms;
        for (std::size_t k = 0; k < s.radius.size(); ++k)
            if (s.radius[k] > rh) ms.push_back(measureSection(s.back[k], s.face[k]));
        // from the hub to the first section on a cylinder: the chord held (as the table)
        area += (ms.front().radius - rh) * ms.front().chord;
        for (std::size_t k = 1; k < ms.size(); ++k)
            area += 0.5 * (ms[k].chord + ms[k - 1].chord) * (ms[k].radius - ms[k - 1].radius);
        const double ear = 4 * area / (std::numbers::pi * R * R);
        EXPECT_NEAR(ear, 0.70, 0.005 * 0.70) << "right-handed " << right;
        // the blade turns the right way: the leading edge is ahead in the sense of rotation
        // (positive about +x for a right-handed propeller), and ahead axially (forward)
        const Vec3 le = s.back[s.at07].front(), te = s.back[s.at07].back();
        const double turn = std::atan2(le.z(), le.y()) - std::atan2(te.z(), te.y());
        EXPECT_GT(right ? turn : -turn, 0);
        EXPECT_GT(le.x(), te.x());
    }
}

TEST(PropellerBlade, BadTablesNameTheRowAndColumn) {
    BladeSpec b = bSeriesBlade(0.25, 4, 1.0, 0.70, 0.167);
    auto message = [](const BladeSpec& s) {
        return freerun::testing::errorText<MeshError>([&] { validate(s); });
    };
    BladeSpec notMonotone = b;
    notMonotone.rows[3].rR = 0.35;
    EXPECT_NE(
        message(notMonotone).find("row 4 (r/R 0.35): r/R must increase, the row before has 0.4"),
        std::string::npos)
        << message(notMonotone);
    BladeSpec zeroChord = b;
    zeroChord.rows[2].cD = 0;
    EXPECT_NE(message(zeroChord).find("row 3 (r/R 0.4): chord c/D 0"), std::string::npos)
        << message(zeroChord);
    BladeSpec thick = b;
    thick.rows[1].tc = 0.6;
    EXPECT_NE(message(thick).find("thickness t/c 0.6"), std::string::npos);
    EXPECT_THROW(bSeriesBlade(0.25, 4, 1.6, 0.70, 0.167), MeshError); // P/D outside the series
    EXPECT_THROW(bSeriesBlade(0.25, 8, 1.0, 0.70, 0.167), MeshError);
    EXPECT_THROW(bSeriesBlade(0.25, 4, 1.0, 1.2, 0.167), MeshError);
}

TEST(BladeSection, ZeroLiftAngleIsThinAerofoilTheory) {
    // parabolic arc of height f: alpha_L0 = -2 f
    const double f = 0.03;
    EXPECT_NEAR(zeroLiftAngle([&](double x) { return 4 * f * x * (1 - x); }), -2 * f, 1e-4 * 2 * f);
    // the a = 0.8 line: alpha_i - c_li / (2 pi) at c_li = 1 (alpha_i = 1.540 deg), over its
    // largest camber 0.0679434: -1.9469 f
    const double aL0 = 1.540 * std::numbers::pi / 180 - 1 / (2 * std::numbers::pi);
    EXPECT_NEAR(zeroLiftAngle([&](double x) { return camber(MeanLine::a08, x, f); }),
                aL0 / 0.0679434 * f, 2e-3 * 1.9469 * f);
}

// The B-series' own sections (Oosterveld & van Oossanen 1975, tables 2-3; spec
// seriesOrdinates): outside 0.6 R the face is flat on the pitch line and the back the
// parabola 1 - P^2 of the largest thickness t, so the section's area is 2/3 t c (the
// trapezoidal sum over 48 cosine-spaced intervals: within 0.2 %) and the back is t at the
// table's position of the largest thickness; inside, the face is raised at the edges by the
// table's V1 t (0.2181 t at the leading edge of r/R = 0.4), and between the table's radii
// the ordinates are linear in r/R (V1 at the leading edge of r/R = 0.45 halfway between
// 0.2181 and 0.1278).
TEST(PropellerBlade, BSeriesOwnSectionsFollowTheSeriesOrdinates) {
    BladeSpec b = bSeriesBlade(0.25, 4, 1.0, 0.70, 0.167);
    b.seriesOrdinates = true;
    BladeRow row = bladeRowAt(b, 0.95);
    const SectionOutline tip = bladeSectionOutline(b, row, 48);
    EXPECT_NEAR(sectionArea(tip) / (2.0 / 3.0 * row.tc), 1, 2e-3);
    double backMax = 0, xMax = 0;
    for (std::size_t i = 0; i < tip.x.size(); ++i) {
        EXPECT_NEAR(tip.face[i], 0, 1e-12);
        if (tip.back[i] > backMax) backMax = tip.back[i], xMax = tip.x[i];
    }
    EXPECT_NEAR(backMax / row.tc, 1, 2e-3);
    EXPECT_NEAR(xMax, 0.5, 0.04);            // 0.5 at 0.9 R and outside; stations 0.033 apart there
    EXPECT_NEAR(tip.back.front(), 0, 1e-12); // sharp edges: no thickness at either end
    EXPECT_NEAR(tip.back.back() - tip.face.back(), 0, 1e-12);
    row = bladeRowAt(b, 0.4);
    EXPECT_NEAR(bladeSectionOutline(b, row, 48).face.front() / row.tc, 0.2181, 1e-12);
    row = bladeRowAt(b, 0.45);
    EXPECT_NEAR(bladeSectionOutline(b, row, 48).face.front() / row.tc, 0.5 * (0.2181 + 0.1278),
                1e-12);
}
