#include "bridge/viaduct_input.h"

#include "bridge/material_reader.h"

namespace tb {
namespace {

class ViaductReader : public TomlReader {
public:
    using TomlReader::TomlReader;
    ViaductInput read() const;

private:
    const toml::table& table(const toml::table& root, const char* key) const {
        const toml::table* t = root[key].as_table();
        if (!t) fail(&root, std::string("expected a [") + key + "] table");
        return *t;
    }
};

ViaductInput ViaductReader::read() const {
    const toml::table root = parse();
    const std::string top = "the viaduct";
    checkKeys(root, {"type", "name", "spans", "first_span_number", "span_length_m", "pier_gap_m", "elements_per_span",
                     "girder_model", "deck_model", "max_shell_width_m", "fixed_bearings", "lateral_bearings", "steel", "cross_frames", "slab",
                     "studs", "ballast", "lateral_panels", "track"},
              top);
    if (require<std::string>(root, "type", top) != "composite-viaduct")
        fail(root.get("type"), "this reader takes type = \"composite-viaduct\"");
    ViaductInput in;
    in.name = require<std::string>(root, "name", top);
    in.spans = requireInteger(root, "spans", top, 1, 100);
    // A part of a longer viaduct keeps the viaduct's span numbers (span 2 alone: 2B08Z).
    in.first_span_number = getInteger(root, "first_span_number", 1, top, 1, 99);
    in.span_length_m = requirePositive(root, "span_length_m", top);
    if (in.spans > 1)
        in.pier_gap_m = requirePositive(root, "pier_gap_m", top);
    else if (root.get("pier_gap_m"))
        fail(root.get("pier_gap_m"), "pier_gap_m applies to more than one span");
    in.elements_per_span = requireInteger(root, "elements_per_span", top, 4, 2000);
    const std::string girder = get<std::string>(root, "girder_model", "beam", top);
    if (girder != "beam" && girder != "shell")
        fail(root.get("girder_model"), "girder_model must be \"beam\" or \"shell\"");
    in.shell = girder == "shell";
    // Keys that only one representation reads: an error in the other, not silence.
    auto onlyFor = [&](const toml::table& t, const char* key, bool shell, const std::string& where) {
        if (t.get(key) && in.shell != shell)
            fail(t.get(key), where + key + " applies to girder_model = \"" + (shell ? "shell" : "beam") + "\" only");
    };
    onlyFor(root, "max_shell_width_m", true, "");
    onlyFor(root, "deck_model", true, "");
    const std::string deck = get<std::string>(root, "deck_model", "plate", top);
    if (deck != "plate" && deck != "solid")
        fail(root.get("deck_model"), "deck_model must be \"plate\" (a shell slab) or \"solid\" (slab, ballast and panels as solids)");
    in.solid_deck = deck == "solid";
    onlyFor(root, "cross_frames", true, "");
    in.max_shell_width_m = get<double>(root, "max_shell_width_m", 2.0, top);
    if (!(in.max_shell_width_m >= 0.05 && in.max_shell_width_m <= 100))
        fail(root.get("max_shell_width_m"), "max_shell_width_m: expected 0.05 to 100 m");
    // Where each span's longitudinally fixed bearings are: at its start, or
    // "paired", the two spans meeting at every other pier fixed on it.
    const std::string fixed = get<std::string>(root, "fixed_bearings", "span-start", top);
    if (fixed != "span-start" && fixed != "paired")
        fail(root.get("fixed_bearings"), "fixed_bearings must be \"span-start\" or \"paired\"");
    in.paired_bearings = fixed == "paired";
    // Where the bearings hold the deck laterally: at each end of a span, or
    // at its longitudinally fixed end only (the other end free to slide both ways).
    const std::string lateral = get<std::string>(root, "lateral_bearings", "each-end", top);
    if (lateral != "each-end" && lateral != "fixed-end")
        fail(root.get("lateral_bearings"), "lateral_bearings must be \"each-end\" or \"fixed-end\"");
    in.lateral_at_fixed_end_only = lateral == "fixed-end";

    const toml::table& st = table(root, "steel");
    checkKeys(st, {"E_Pa", "poisson", "density_kg_m3", "web_height_m", "web_thickness_m",
                   "web_spacing_m", "bottom_flange_width_m", "bottom_flange_thickness_m",
                   "top_flange_width_m", "top_flange_thickness_m", "stiffener_width_m",
                   "stiffener_thickness_m", "web_stiffeners", "flange_stiffeners_per_cell",
                   "added_mass_kg_m", "torsion_factor"},
              "[steel]");
    in.steel = readMaterial(*this, st, "[steel]");
    in.web_height_m = requirePositive(st, "web_height_m", "[steel]");
    in.web_thickness_m = requirePositive(st, "web_thickness_m", "[steel]");
    in.web_spacing_m = requirePositive(st, "web_spacing_m", "[steel]");
    in.bottom_flange_width_m = requirePositive(st, "bottom_flange_width_m", "[steel]");
    if (in.bottom_flange_width_m < 2 * in.web_spacing_m)
        fail(st.get("bottom_flange_width_m"), "[steel].bottom_flange_width_m must reach the outer webs (2 web_spacing_m)");
    in.bottom_flange_thickness_m = requirePositive(st, "bottom_flange_thickness_m", "[steel]");
    in.top_flange_width_m = requirePositive(st, "top_flange_width_m", "[steel]");
    in.top_flange_thickness_m = requirePositive(st, "top_flange_thickness_m", "[steel]");
    onlyFor(st, "stiffener_width_m", true, "[steel].");
    onlyFor(st, "stiffener_thickness_m", true, "[steel].");
    onlyFor(st, "web_stiffeners", true, "[steel].");
    onlyFor(st, "flange_stiffeners_per_cell", true, "[steel].");
    onlyFor(st, "torsion_factor", false, "[steel].");
    if (in.shell) {
        in.stiffener_width_m = requirePositive(st, "stiffener_width_m", "[steel]");
        in.stiffener_thickness_m = requirePositive(st, "stiffener_thickness_m", "[steel]");
        // Counts of their own, so that refining the mesh does not add stiffeners.
        for (auto [key, count] : {std::pair{"web_stiffeners", &in.web_stiffeners},
                                  std::pair{"flange_stiffeners_per_cell", &in.flange_stiffeners_per_cell}}) {
            *count = requireInteger(st, key, "[steel]", 0, 20);
        }
    }
    // A beam has no cross-section distortion, shear lag or stud flexibility
    // in torsion: an effective factor on Bredt's constant stands for them.
    in.torsion_factor = get<double>(st, "torsion_factor", 1.0, "[steel]");
    if (!(in.torsion_factor > 0 && in.torsion_factor <= 1))
        fail(st.get("torsion_factor"), "[steel].torsion_factor must lie in (0, 1]");
    in.steel_added_kg_m = requirePositive(st, "added_mass_kg_m", "[steel]", true);

    if (in.shell) {
        const toml::table& cf = table(root, "cross_frames");
        checkKeys(cf, {"spacing_m", "diagonal_area_m2", "end_diaphragm_thickness_m", "strut_depth_m", "strut_thickness_m"},
                  "[cross_frames]");
        in.cross_frame_spacing_m = requirePositive(cf, "spacing_m", "[cross_frames]");
        in.cross_frame_area_m2 = requirePositive(cf, "diagonal_area_m2", "[cross_frames]");
        in.end_diaphragm_thickness_m = requirePositive(cf, "end_diaphragm_thickness_m", "[cross_frames]");
        for (const auto& [key, other] : {std::pair{"strut_depth_m", "strut_thickness_m"},
                                         std::pair{"strut_thickness_m", "strut_depth_m"}})
            if (cf.contains(key) && !cf.contains(other))
                fail(cf.get(key), std::string("[cross_frames].") + key + " needs " + other + " beside it");
        if (cf.contains("strut_depth_m")) {
            in.strut_depth_m = requirePositive(cf, "strut_depth_m", "[cross_frames]");
            in.strut_thickness_m = requirePositive(cf, "strut_thickness_m", "[cross_frames]");
        }
    }

    const toml::table& sl = table(root, "slab");
    checkKeys(sl, {"E_Pa", "poisson", "density_kg_m3", "width_m", "thickness_m"}, "[slab]");
    in.concrete = readMaterial(*this, sl, "[slab]");
    in.slab_width_m = requirePositive(sl, "width_m", "[slab]");
    if (in.slab_width_m < 2 * in.web_spacing_m)
        fail(sl.get("width_m"), "[slab].width_m must reach over the outer webs");
    in.slab_thickness_m = requirePositive(sl, "thickness_m", "[slab]");

    const toml::table& su = table(root, "studs");
    checkKeys(su, {"stiffness_N_m", "per_metre"}, "[studs]");
    in.stud_N_m = requirePositive(su, "stiffness_N_m", "[studs]");
    in.studs_per_m = requirePositive(su, "per_metre", "[studs]");

    const toml::table& ba = table(root, "ballast");
    checkKeys(ba, {"E_Pa", "poisson", "density_kg_m3", "width_m", "depth_m"}, "[ballast]");
    in.ballast = readMaterial(*this, ba, "[ballast]");
    in.ballast_width_m = requirePositive(ba, "width_m", "[ballast]");
    if (in.ballast_width_m > in.slab_width_m)
        fail(ba.get("width_m"), "[ballast].width_m must not exceed the slab's width");
    in.ballast_depth_m = requirePositive(ba, "depth_m", "[ballast]");

    const toml::table& lp = table(root, "lateral_panels");
    checkKeys(lp, {"E_Pa", "poisson", "density_kg_m3", "width_m", "height_m"}, "[lateral_panels]");
    in.panel = readMaterial(*this, lp, "[lateral_panels]");
    in.panel_width_m = requirePositive(lp, "width_m", "[lateral_panels]");
    in.panel_height_m = requirePositive(lp, "height_m", "[lateral_panels]");
    // Solid bricks may not overlap: the ballast between the panels, the top
    // flanges under the slab.
    if (in.solid_deck && in.ballast_width_m / 2 > in.slab_width_m / 2 - in.panel_width_m)
        fail(ba.get("width_m"), "[ballast].width_m must leave room for the lateral panels at the slab's edges (deck_model = \"solid\")");
    if (in.solid_deck && in.web_spacing_m + in.top_flange_width_m / 2 > in.slab_width_m / 2)
        fail(st.get("top_flange_width_m"), "[steel]: the outer top flanges must lie under the slab (deck_model = \"solid\")");

    const toml::table& tr = table(root, "track");
    checkKeys(tr, {"track_centres_y_m", "rail_spacing_m", "rail_E_Pa", "rail_poisson",
                   "rail_density_kg_m3", "rail_A_m2", "rail_Iy_m4", "rail_Iz_m4", "rail_J_m4",
                   "rail_height_m", "pad_stiffness_N_m", "pad_lateral_stiffness_N_m",
                   "sleeper_mass_kg", "sleeper_spacing_m"},
              "[track]");
    in.track_centres_y_m = getNumbers(tr, "track_centres_y_m", -1, "[track]");
    if (in.track_centres_y_m.empty()) fail(&tr, "[track] needs track_centres_y_m = [y, ...]");
    in.rail_spacing_m = requirePositive(tr, "rail_spacing_m", "[track]");
    for (double c : in.track_centres_y_m)
        if (std::abs(c) + in.rail_spacing_m / 2 > in.ballast_width_m / 2)
            fail(tr.get("track_centres_y_m"), "[track]: every rail must lie on the ballast");
    in.rail = readMaterial(*this, tr, "[track]", "rail_E_Pa", "rail_poisson", "rail_density_kg_m3");
    in.rail_A_m2 = requirePositive(tr, "rail_A_m2", "[track]");
    in.rail_Iy_m4 = requirePositive(tr, "rail_Iy_m4", "[track]");
    in.rail_Iz_m4 = requirePositive(tr, "rail_Iz_m4", "[track]");
    in.rail_J_m4 = requirePositive(tr, "rail_J_m4", "[track]");
    in.rail_height_m = requirePositive(tr, "rail_height_m", "[track]");
    in.pad_N_m = requirePositive(tr, "pad_stiffness_N_m", "[track]");
    in.pad_lateral_N_m = requirePositive(tr, "pad_lateral_stiffness_N_m", "[track]");
    in.sleeper_kg = requirePositive(tr, "sleeper_mass_kg", "[track]");
    in.sleeper_spacing_m = requirePositive(tr, "sleeper_spacing_m", "[track]");
    return in;
}

}  // namespace

ViaductInput readViaductInput(const std::string& path) { return ViaductReader(path).read(); }

}  // namespace tb
