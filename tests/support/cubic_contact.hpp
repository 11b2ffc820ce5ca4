#pragma once
// A cubic penalty for the kernel's tests: p = 1e9 δ³ Pa for δ > 0 (m), its slope 3e9 δ² Pa/m.
#include <vfsim/contact.hpp>

namespace vfsim::testing {

struct CubicContact final : Contact {
    void pressure(double d, double& p, double& dp) const noexcept override {
        p = d > 0 ? 1e9 * d * d * d : 0.0;
        dp = d > 0 ? 3e9 * d * d : 0.0;
    }
};

}  // namespace vfsim::testing
