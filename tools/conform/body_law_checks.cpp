// Conformance checks of a BodyLaw (a body force −(k u + c u̇) per volume, vfsim/body_law.hpp).
//
// The law has two numbers per density, so the checks are about them: finite at densities
// 1–3000 kg/m³, a restoring stiffness k ≥ 0 and a dissipating damping c ≥ 0 (the kernel adds
// k M₁ and c M₁: a negative one destabilises), not both zero at the registered values for
// some density (a law that adds nothing is a mistake), a non-finite or non-positive density
// refused with Status::inadmissible, and reentrancy.
#include <cmath>

#include <vfsim/body_law.hpp>

#include "conform/checks.hpp"

namespace vfsim::conform {

void check_body_law(const TypeEntry& entry, const ParamValues& v, TypeReport& r) {
    const auto law = make_instance<BodyLaw>(entry, v);
    const BodyLaw& b = *law;
    auto& out = r.checks;
    const double densities[] = {1.0, 1.2, 500.0, 1000.0, 1043.0, 3000.0};  // kg/m³: air … dense tissue

    int refused = 0, infinite = 0, negative = 0, nonzero = 0;
    double k_max = 0, c_max = 0;
    for (double rho : densities) {
        BodyCoefficients bc{NAN, NAN};
        if (b.coefficients(rho, bc) != Status::ok) {
            ++refused;
            continue;
        }
        if (!std::isfinite(bc.stiffness) || !std::isfinite(bc.damping)) ++infinite;
        if (bc.stiffness < 0 || bc.damping < 0) ++negative;
        if (bc.stiffness != 0 || bc.damping != 0) ++nonzero;
        k_max = std::max(k_max, std::abs(bc.stiffness));
        c_max = std::max(c_max, std::abs(bc.damping));
    }
    r.scale = "max k = " + sci(k_max) + " Pa/m^2, max c = " + sci(c_max) + " Pa*s/m^2 (densities 1-3000 kg/m^3)";
    out.push_back(
        row("densities 1-3000 kg/m^3 evaluate", "Status::ok", std::to_string(refused) + " refused", refused == 0));
    out.push_back(row("k, c finite", "all", std::to_string(infinite) + " not finite", infinite == 0));
    out.push_back(row("k >= 0 and c >= 0 (restoring, dissipating)", "all", std::to_string(negative) + " negative",
                      negative == 0));
    out.push_back(
        row("the law adds something (k or c != 0)", "at some density", std::to_string(nonzero) + " of 6", nonzero > 0));
    {
        int ok = 0;
        BodyCoefficients bc;
        for (double rho : {static_cast<double>(NAN), static_cast<double>(INFINITY), 0.0, -1000.0})
            ok += b.coefficients(rho, bc) == Status::inadmissible;
        out.push_back(
            row("density NaN, inf, 0, < 0 -> Status::inadmissible", "all", std::to_string(ok) + "/4", ok == 4));
    }
    out.push_back(reentrancy_row([&] {
        std::vector<double> res;
        for (double rho : densities) {
            BodyCoefficients bc{NAN, NAN};
            res.push_back(static_cast<double>(b.coefficients(rho, bc)));
            res.push_back(bc.stiffness);
            res.push_back(bc.damping);
        }
        return res;
    }));
}

}  // namespace vfsim::conform
