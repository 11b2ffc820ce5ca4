// Plugin entry point of wra_tract: declares the parameters once and registers the tract coupling.
#include <vfsim/error.hpp>
#include <vfsim/plugin.hpp>

#include "wra_tract.hpp"

namespace {

vfsim::ParamList wra_tract_params() {
    vfsim::ParamList p;
    p.string("flow_rate", "signal of the glottal flow rate per unit depth q (m²/s)")
        .fallback(std::string("flow_rate_m2_s"));
    p.real("depth", "m", "depth factor L_VF: the tract's volume velocity is U_g = depth·q").fallback(0.02).positive();
    p.real("length", "m", "tract length L; N = 2L/(c·dt) must be an even integer").fallback(0.1715).positive();
    p.real("sound_speed", "m/s", "speed of sound c").fallback(343.0).positive();
    p.real("rho", "kg/m^3", "air density ρ (Z = ρc/A)").fallback(1.2).positive();
    p.string("area", "area function: uniform (area_m2), story_neutral (spec §3.4, Story 2005), table (area_file)")
        .fallback(std::string("story_neutral"))
        .one_of({"uniform", "story_neutral", "table"});
    p.real("area_m2", "m^2", "cross-section of the uniform tube").fallback(3e-4).positive();
    p.string("area_file",
             "CSV of distance from the glottis (m), area (m²), relative to the deck; used with area = \"table\"")
        .fallback(std::string());
    p.real("loss", "1", "amplitude factor γ per section traversal (1: lossless)").fallback(1.0).range(1e-6, 1.0);
    p.string("lips", "lip termination: rl (piston in a baffle, parallel R–L), closed (reflection +1), open (−1)")
        .fallback(std::string("rl"))
        .one_of({"rl", "closed", "open"});
    p.real("lip_prewarp_hz", "Hz",
           "R–L lips: pre-warp the bilinear transform to be exact at this frequency (< 1/(2 dt)); 0: the "
           "reference's form, exact at 0 Hz")
        .fallback(0.0)
        .range(0.0, 1e9);
    p.real("distance", "m", "distance r of tract_p_radiated_pa on the lip axis").fallback(1.0).positive();
    return p;
}

void register_all(vfsim::Registry& r) {
    r.add<vfsim::Coupling>(
        "wra_tract", "wave-reflection-analog vocal tract fed by the glottal flow rate (loads no surface)",
        wra_tract_params(),
        [](const vfsim::ParamValues& v) {
            using namespace vfsim::acoustics;
            TractParameters p;
            p.flow_rate = v.string("flow_rate");
            p.depth = v.real("depth");
            p.length = v.real("length");
            p.sound_speed = v.real("sound_speed");
            p.rho = v.real("rho");
            const std::string& a = v.string("area");
            p.area = a == "uniform" ? AreaFunction::uniform
                                    : (a == "table" ? AreaFunction::table : AreaFunction::story_neutral);
            p.area_m2 = v.real("area_m2");
            if (p.area == AreaFunction::table) {
                if (v.string("area_file").empty())
                    throw vfsim::Error("wra_tract: area = \"table\" needs area_file = \"<csv of x_m, area_m2>\"");
                read_area_table(v.string("area_file"), "area_file", p.table_x, p.table_area);
            }
            p.loss = v.real("loss");
            const std::string& l = v.string("lips");
            p.lips = l == "closed" ? LipLoad::closed : (l == "open" ? LipLoad::open : LipLoad::rl);
            p.lip_prewarp_hz = v.real("lip_prewarp_hz");
            p.distance = v.real("distance");
            return std::make_unique<WraTract>(p);
        },
        {{"length", 0.343}});  // N = 2 at the conformance suite's Δt = 1 ms (the decks: 0.1715 m, N = 80 at 12.5 µs)
}

}  // namespace

VFSIM_PLUGIN("wra_tract", "1.0.0", register_all)
