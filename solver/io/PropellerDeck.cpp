#include "PropellerDeck.hpp"

#include "mesh/generators/HullOfRevolution.hpp"
#include "solver/io/Deck.hpp"
#include "solver/io/FirstCellHeight.hpp"

#include <numbers>

namespace freerun::io {

namespace {

/// A geometry library message without its "propeller: " prefix (the key path says it).
std::string found(const mesh::MeshError& e) {
    const std::string what = e.what(), prefix = "propeller: ";
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

Schema buildDeckSchema() {
    const Schema output = mapOf({
        withDefault("directory", text(), "results",
                    "Folder of <case>.step, <case>.stl and summary.json, relative to the deck."),
        withDefault("step", boolean(), "true", "Write the solid as STEP (OpenCASCADE)."),
        withDefault("stl", boolean(), "true", "Write the surface as STL."),
    });
    return mapOf({
        caseName("Case name: the files' stem."),
        required("propeller", propellerSchema(), "The propeller (docs/propellers.md)."),
        section("cad", propellerCadSchema(true), "How the solid is built."),
        section("output", output, "What is written, where."),
    });
}

std::vector<Field> bladeTableFields() {
    return {
        required("rows", listOf(numberList(7)).minItems(3),
                 "One row per radius, [r/R, c/D, P/D, t/c, f/c, skew_deg, rake/D]: radius "
                 "over tip radius (increasing, the first at most 1.5 hub ratios, the last at "
                 "most 1), chord over diameter (> 0; 0 only in a last row at r/R = 1, an "
                 "outline closed at the tip), pitch over diameter (> 0), largest thickness "
                 "over chord (0 to 0.5), largest camber over chord (|f/c| < 0.2), skew of the "
                 "mid-chord in degrees (positive against the rotation, |skew| < 90) and rake "
                 "over diameter (positive aft)."),
        withDefault("thickness", oneOf({"naca66", "naca4"}), "naca66",
                    "Thickness form: NACA 66 (TMB modified, Brockett 1966) or NACA 4-digit."),
        withDefault("mean_line", oneOf({"a08", "naca4"}), "a08",
                    "Mean line: NACA a = 0.8 or NACA 4-digit (largest camber at 0.4 c)."),
    };
}

/// The blade, hub and duct of the `propeller` block, as the geometry library takes them.
mesh::PropellerModel readModel(const DeckNode& p) {
    mesh::PropellerModel m;
    const DeckNode blade = p["blade"];
    const double D = p["diameter"].number(), hubRatio = p["hub_ratio"].number();
    const int Z = p["blades"].integer();
    if (blade["type"].string() == "bseries") {
        try {
            m.blade = mesh::bSeriesBlade(D, Z, blade["pitch_ratio"].number(),
                                         blade["area_ratio"].number(), hubRatio);
            m.blade.seriesOrdinates = blade["section_form"].string() == "series";
        } catch (const mesh::MeshError& e) {
            throw blade.error(found(e), "a propeller inside the B-series (docs/propellers.md)");
        }
    } else {
        m.blade.diameter = D;
        m.blade.blades = Z;
        m.blade.hubRatio = hubRatio;
        m.blade.thickness = mesh::thicknessFormFromName(blade["thickness"].string());
        m.blade.meanLine = mesh::meanLineFromName(blade["mean_line"].string());
        const DeckNode rows = blade["rows"];
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const std::vector<double> v = rows.at(i).numbers();
            m.blade.rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6]});
        }
        try {
            mesh::validate(m.blade);
        } catch (const mesh::BladeRowError& e) {
            throw rows.at(e.row).error(found(e), "a blade table row as the key's description says");
        } catch (const mesh::MeshError& e) {
            throw rows.error(found(e), "a blade table as the key's description says");
        }
    }
    m.blade.rightHanded = p["hand"].string() == "right";
    m.hub.forward = p["hub"]["forward"].number();
    m.hub.aft = p["hub"]["aft"].number();
    if (p.has("duct")) {
        const DeckNode d = p["duct"];
        m.duct = mesh::DuctSpec{d["inner_diameter"].number(), d["length"].number(),
                                d["thickness_ratio"].number(), d["centre"].number()};
    }
    return m;
}

} // namespace

Schema propellerCadSchema(bool stl) {
    std::vector<Field> fields = {
        withDefault("sections", integer().ge(5).le(200), "17",
                    "Blade sections from inside the hub to the tip, clustered at both ends; "
                    "0.7 R is one of them. More sections take longer to fuse with the hub "
                    "(13: about 15 s, 25: about 2 min for a 4-bladed propeller)."),
        withDefault("chord_points", integer().ge(8).le(400), "24",
                    "Chordwise intervals of each section's back and face (cosine spaced)."),
    };
    if (stl)
        fields.push_back(optional("stl_size", number("m").gt(0), "D / 60",
                                  "Largest triangle edge of the STL surface."));
    return mapOf(std::move(fields));
}

mesh::PropellerModel readPropellerModel(const DeckNode& p, const DeckNode& cad) {
    mesh::PropellerModel m = readModel(p);
    m.sections = cad["sections"].integer();
    m.chordPoints = cad["chord_points"].integer();
    try {
        mesh::validate(m);
    } catch (const mesh::MeshError& e) {
        const std::string what = found(e);
        const DeckNode at = what.find("duct") != std::string::npos && p.has("duct") ? p["duct"]
                            : what.find("hub") != std::string::npos                 ? p["hub"]
                                                                                    : p;
        throw at.error(what, "a hub and duct that fit the blades");
    }
    return m;
}

std::vector<Field> propellerMeshFields() {
    const Schema region = mapOf({
        optional("diameter", number("m").gt(0), "0.1 D clear of the propeller's largest radius",
                 "Diameter of the rotating region, a cylinder on the axis."),
        optional("forward", number("m").gt(0), "0.1 D ahead of the propeller",
                 "Its end ahead of the propeller plane (x > 0)."),
        optional("aft", number("m").gt(0), "0.1 D behind the propeller",
                 "Its end behind the propeller plane (at x = -aft)."),
    });
    const Schema domain = mapOf({
        optional("diameter", number("m").gt(0), "8 D", "Diameter of the domain's cylinder."),
        optional("upstream", number("m").gt(0), "4 D",
                 "Inlet ahead of the propeller plane (at x = +upstream: the water comes from "
                 "+x, against the thrust)."),
        optional("downstream", number("m").gt(0), "8 D",
                 "Outlet behind the propeller plane (at x = -downstream)."),
    });
    const Schema sizes = mapOf({
        optional("blade", number("m").gt(0), "0.03 D", "Element size on the blades, hub and duct."),
        optional("edge", number("m").gt(0), "a quarter of `blade`",
                 "Least element size, where the walls curve (leading and trailing edges, "
                 "tip); at least a twentieth of `blade`."),
        optional("region", number("m").gt(0), "0.06 D", "Element size in the rotating region."),
        optional("far", number("m").gt(0), "0.5 D", "Element size at the domain's boundary."),
        withDefault("curvature_points", number().ge(0).le(100), "12",
                    "Elements per 2 pi radius of curvature of the walls (0: no refinement by "
                    "curvature)."),
    });
    const FirstCellHeightFields height = firstCellHeightFields(
        "first_height", "Height of the first layer on the wall, m", "c(0.7 R)",
        "The blade section's speed through the water at 0.7 R for target_yplus, m/s: "
        "sqrt(V^2 + (0.7 pi n D)^2).");
    const Schema layers = mapOf({
        required("count", integer().ge(1).le(50), "Number of layers."),
        height.height,
        height.targetYPlus,
        height.speed,
        withDefault("growth_ratio", number().ge(1).le(3), "1.2",
                    "Height of a layer over the one below it."),
    });
    return {
        required("propeller", propellerSchema(),
                 "The propeller, as in a propeller deck (docs/propeller-deck-reference.md)."),
        section("cad", propellerCadSchema(false), "How the blades are lofted."),
        section("rotating_region", region,
                "The cylinder turning with the propeller: the cell zone `rotating` (the rest "
                "is `stationary`), for a `rotating_zones` entry with a `zone` cell set."),
        section("domain", domain, "The stationary cylinder round it."),
        withDefault("clocking_deg", number("deg").ge(-360).le(360), "0",
                    "The propeller turned about +x in the mesh (blade 0 off +y by this "
                    "angle): a turn of 360/Z deg puts the blades where their neighbours were, "
                    "which must leave an MRF result unchanged but for the mesh."),
        section("sizes", sizes, "Element sizes (tetrahedra; docs/propellers.md, \"Meshing\")."),
        optional("layers", layers, "no layers (tetrahedra on the walls)",
                 "Prism layers on the blades, hub and duct (docs/propellers.md, \"Prism "
                 "layers\"): the wall's triangles grown into the fluid along their normals."),
    };
}

mesh::PropellerMeshSpec readPropellerMesh(const DeckNode& n, double kinematicViscosity) {
    const mesh::PropellerModel model = readPropellerModel(n["propeller"], n["cad"]);
    mesh::PropellerMeshSpec s = mesh::propellerMeshDefaults(model);
    auto take = [&](const char* block, const char* key, double& value) {
        if (n.has(block) && n[block].has(key)) value = n[block][key].number();
    };
    take("rotating_region", "diameter", s.regionDiameter);
    take("rotating_region", "forward", s.regionForward);
    take("rotating_region", "aft", s.regionAft);
    take("domain", "diameter", s.domainDiameter);
    take("domain", "upstream", s.upstream);
    take("domain", "downstream", s.downstream);
    take("sizes", "blade", s.bladeSize);
    s.edgeSize = 0.25 * s.bladeSize;
    take("sizes", "edge", s.edgeSize);
    take("sizes", "region", s.regionSize);
    take("sizes", "far", s.farSize);
    s.curvaturePoints = n["sizes"]["curvature_points"].number();
    s.clocking = n["clocking_deg"].number() * std::numbers::pi / 180;
    if (n.has("layers")) {
        const DeckNode L = n["layers"];
        s.layers.count = L["count"].integer();
        s.layers.growth = L["growth_ratio"].number();
        checkFirstCellHeightChoice(L, L, "first_height", "mesh.layers.");
        if (L.has("first_height")) {
            s.layers.firstHeight = L["first_height"].number();
        } else {
            const double chord = mesh::bladeRowAt(model.blade, 0.7).cD * model.blade.diameter;
            try {
                s.layers.firstHeight = mesh::firstCellHeightForYPlus(
                    L["target_yplus"].number(), L["speed"].number(), chord, kinematicViscosity);
            } catch (const mesh::MeshError& e) {
                throw L["target_yplus"].error(e.what(),
                                              "a y+ target at a turbulent Reynolds number");
            }
        }
    }
    try {
        mesh::validate(s);
    } catch (const mesh::MeshError& e) {
        const std::string what = found(e);
        const char* block = what.rfind("rotating region", 0) == 0 ? "rotating_region"
                            : what.rfind("domain", 0) == 0        ? "domain"
                            : what.rfind("sizes", 0) == 0         ? "sizes"
                            : what.rfind("prism layers", 0) == 0  ? "layers"
                                                                  : nullptr;
        const DeckNode at = block && n.has(block) ? n[block] : n;
        throw at.error(what, "a rotating region that holds the propeller, inside the domain, "
                             "with sizes that grow outwards");
    }
    return s;
}

Schema propellerSchema() {
    const Schema hub = mapOf({
        required("forward", number("m").gt(0), "Its end ahead of the propeller plane (x > 0)."),
        required("aft", number("m").gt(0), "Its end behind the propeller plane (x < 0)."),
    });
    const Schema blade = variantOf({
        {"bseries",
         "A Wageningen B-series blade from its table of dimensions (Kuiper 1992): rake 15 "
         "deg, the series' skew, for 4 blades its pitch reduced towards the root, and "
         "sections by `section_form` (docs/propellers.md).",
         {required("pitch_ratio", number().ge(0.5).le(1.4), "P/D at 0.7 R and outside."),
          required("area_ratio", number().ge(0.3).le(1.05), "Expanded area ratio AE/A0."),
          withDefault("section_form", oneOf({"naca66_a08", "series"}), "naca66_a08",
                      "The sections: naca66_a08, NACA 66 thickness on the a = 0.8 mean line with "
                      "the camber of the series' zero-lift angle; series, the series' own "
                      "ordinates (Oosterveld & van Oossanen 1975, tables 2-3: flat face and "
                      "parabolic back outside 0.6 R, sharp leading and trailing edges).")}},
        {"table", "A blade from a radial table, the way propeller drawings give it.",
         bladeTableFields()},
    });
    const Schema duct = mapOf({
        required("inner_diameter", number("m").gt(0),
                 "At the duct's narrowest (its largest thickness); larger than the diameter."),
        required("length", number("m").gt(0),
                 "Chord of the duct's section, its leading edge forward (+x)."),
        withDefault("thickness_ratio", number().gt(0).lt(0.4), "0.12",
                    "t / length of its NACA 4-digit section (symmetric)."),
        withDefault("centre", number("m"), "0", "x of the duct's mid-length."),
    });
    return mapOf({
        required("diameter", number("m").gt(0), "Propeller diameter D."),
        required("blades", integer().ge(2).le(12), "Number of blades Z (B-series: 2 to 7)."),
        withDefault("hand", oneOf({"right", "left"}), "right",
                    "Right-handed: clockwise seen from behind, looking forward along the "
                    "thrust axis +x."),
        required("hub_ratio", number().gt(0).lt(1),
                 "Hub diameter over D (the B-series': 0.167, 0.18 for 3 blades)."),
        required("hub", hub, "The hub, a cylinder on the axis."),
        required("blade", blade, "The blade's geometry."),
        optional("duct", duct, "no duct", "A duct round the propeller (a thruster)."),
    });
}

const Schema& propellerDeckSchema() {
    static const Schema schema = buildDeckSchema();
    return schema;
}

std::string propellerDeckReferenceMarkdown() {
    std::string md =
        "# Propeller deck reference\n\n"
        "<!-- Generated from solver/io/PropellerDeck.cpp; do not edit. Regenerate with "
        "FREERUN_UPDATE_DOCS=1 ./test_deck_reference -->\n\n"
        "A propeller deck is the YAML file of `freerun propeller DECK.yaml`: a propeller as "
        "drawings give it, written as a CAD solid (STEP) and an STL surface, with a summary "
        "of the geometry measured back from the blade (docs/propellers.md). Units are SI; "
        "angles are in degrees where the key ends in `_deg`. The propeller axis is +x, the "
        "direction of thrust; blade 0 points along +y.\n\n";
    md += referenceMarkdown(propellerDeckSchema());
    return md;
}

PropellerDeck loadPropellerDeck(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
    const Deck deck = Deck::load(file, overrides, propellerDeckSchema());
    const DeckNode root = deck.root();
    PropellerDeck d;
    d.file = file;
    d.name = root["case"].string();
    const DeckNode p = root["propeller"];
    const DeckNode cad = root["cad"];
    d.model = readPropellerModel(p, cad);
    if (cad.has("stl_size")) d.stlSize = cad["stl_size"].number();
    d.outputDirectory = deck.resolve(root["output"]["directory"].string());
    d.step = root["output"]["step"].flag();
    d.stl = root["output"]["stl"].flag();
    return d;
}

} // namespace freerun::io
