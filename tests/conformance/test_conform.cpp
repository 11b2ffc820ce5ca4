// Unit tests of the conformance machinery (tools/conform/) and of the example values of
// the registry (TypeEntry::example): instantiation from defaults + examples with the deck's
// rules, the finite-difference study and its order test, the exponent fit, the reentrancy row,
// and a clean law and a broken law through check_type().
#include <catch2/catch.hpp>

#include <cmath>

#include <vfsim/error.hpp>
#include <vfsim/registry.hpp>

#include "conform/checks.hpp"
#include "conform/conform.hpp"

using namespace vfsim;

namespace {

/// S = λ tr(E) I + 2μE (Saint Venant–Kirchhoff), optionally with C(0,0) of the wrong sign.
class Svk final : public Material {
public:
    Svk(double E, double nu, bool wrong_sign)
        : lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu))), wrong_(wrong_sign) {}
    Status stress(const StressPoint& p, Mat3& S, Tensor4* C) const noexcept override {
        if (!p.F.allFinite() || !(p.F.determinant() > 0)) return Status::inadmissible;
        const Mat3 E = 0.5 * (p.F.transpose() * p.F - Mat3::Identity());
        S = lambda_ * E.trace() * Mat3::Identity() + 2 * mu_ * E;
        if (C) {
            C->setZero();
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    (*C)(3 * i + i, 3 * j + j) += lambda_;
                    (*C)(3 * i + j, 3 * i + j) += mu_;
                    (*C)(3 * i + j, 3 * j + i) += mu_;
                }
            if (wrong_) (*C)(0, 0) = -(*C)(0, 0);
        }
        return Status::ok;
    }
    double reference_density() const override { return 1000.0; }

private:
    double lambda_, mu_;
    bool wrong_;
};

ParamList svk_params() {
    ParamList p;
    p.real("E", "Pa", "Young's modulus").positive();
    p.real("nu", "1", "Poisson ratio").range(-1.0, 0.5, true, true);
    p.real("rho", "kg/m^3", "density").fallback(1000.0).positive();
    return p;
}

void add_svk(Registry& r, const std::string& name, bool wrong, ParamExample example) {
    r.add<Material>(
        name, "test law", svk_params(),
        [wrong](const ParamValues& v) { return std::make_unique<Svk>(v.real("E"), v.real("nu"), wrong); },
        std::move(example));
}

const conform::CheckResult* find_row(const conform::TypeReport& r, const std::string& prefix) {
    for (const auto& c : r.checks)
        if (c.name.rfind(prefix, 0) == 0) return &c;
    return nullptr;
}

}  // namespace

TEST_CASE("registry: example values are stored; the 4-argument add keeps working", "[conform]") {
    Registry r;
    add_svk(r, "good", false, {{"E", 2.5e3}, {"nu", 0.4}});
    r.add<Material>("no_example", "test law", svk_params(),
                    [](const ParamValues& v) { return std::make_unique<Svk>(v.real("E"), v.real("nu"), false); });
    const TypeEntry* e = r.find(Kind::material, "good");
    REQUIRE(e);
    CHECK(e->example.size() == 2);
    CHECK(std::get<double>(e->example.at("E")) == 2.5e3);
    CHECK(r.find(Kind::material, "no_example")->example.empty());
}

TEST_CASE("conform: instantiation values = defaults + example, validated like a deck", "[conform]") {
    Registry r;
    add_svk(r, "good", false, {{"E", 2.5e3}, {"nu", 0.4}});
    add_svk(r, "missing", false, {{"E", 2.5e3}});  // nu required, no value
    add_svk(r, "undeclared", false, {{"E", 2.5e3}, {"nu", 0.4}, {"mu", 1.0}});
    add_svk(r, "out_of_range", false, {{"E", -1.0}, {"nu", 0.4}});
    const ParamValues v = conform::instantiation_values(*r.find(Kind::material, "good"));
    CHECK(v.real("E") == 2.5e3);
    CHECK(v.real("rho") == 1000.0);  // the default filled in
    auto message = [&](const char* name) {
        try {
            conform::instantiation_values(*r.find(Kind::material, name));
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("missing").find("missing required key 'nu'") != std::string::npos);
    CHECK(message("undeclared").find("unknown key 'mu'") != std::string::npos);
    CHECK(message("out_of_range").find("out of range") != std::string::npos);
    // ... and check_type reports it as a failed row instead of running the suite
    const conform::TypeReport rep = conform::check_type(*r.find(Kind::material, "missing"));
    CHECK(rep.failures() == 1);
    CHECK(find_row(rep, "example parameters valid")->outcome == conform::Outcome::fail);
}

TEST_CASE("conform: a clean law passes, a wrong tangent fails the tangent rows", "[conform]") {
    Registry r;
    add_svk(r, "good", false, {{"E", 2.5e3}, {"nu", 0.4}});
    add_svk(r, "bad", true, {{"E", 2.5e3}, {"nu", 0.4}});
    const conform::TypeReport good = conform::check_type(*r.find(Kind::material, "good"));
    INFO(conform::format_report(good));
    CHECK(good.failures() == 0);
    CHECK(good.checks.size() >= 12);
    const conform::TypeReport bad = conform::check_type(*r.find(Kind::material, "bad"));
    INFO(conform::format_report(bad));
    CHECK(find_row(bad, "tangent dP/dF vs central differences")->outcome == conform::Outcome::fail);
    CHECK(find_row(bad, "tangent dP/dF: FD error order")->outcome == conform::Outcome::fail);
    CHECK(find_row(bad, "S symmetric")->outcome == conform::Outcome::pass);
    CHECK(conform::format_report(bad).find("FAIL") != std::string::npos);
}

TEST_CASE("conform: central-difference study and its order test", "[conform]") {
    // g(s) = sin(1 + s): derivative cos(1); a wrong "tangent" 1.1 cos(1) stalls at 0.1 cos(1).
    const auto g = [](double s) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(1, std::sin(1 + s)); };
    const conform::FdStudy ok = conform::central_study(g, Eigen::VectorXd::Constant(1, std::cos(1.0)), 1e-2, 1e-6);
    CHECK(ok.best_error() / std::cos(1.0) < 1e-9);
    const auto ratios = ok.truncation_ratios();
    REQUIRE(ratios.size() >= 3);
    for (double q : ratios) CHECK(q == Approx(4.0).margin(0.1));
    const conform::FdStudy bad =
        conform::central_study(g, Eigen::VectorXd::Constant(1, 1.1 * std::cos(1.0)), 1e-2, 1e-6);
    CHECK(bad.best_error() / std::cos(1.0) == Approx(0.1).epsilon(1e-3));
}

TEST_CASE("conform: fitted exponents", "[conform]") {
    std::vector<double> x, y3, y0, zero;
    for (int k = 0; k < 10; ++k) {
        const double d = std::ldexp(1e-5, -k);
        x.push_back(d);
        y3.push_back(7 * d * d * d);
        y0.push_back(2.0);
        zero.push_back(0.0);
    }
    CHECK(conform::fitted_exponent(x, y3) == Approx(3.0).margin(1e-9));
    CHECK(conform::fitted_exponent(x, y0) == Approx(0.0).margin(1e-9));
    CHECK(std::isinf(conform::fitted_exponent(x, zero)));
}

TEST_CASE("conform: reentrancy row", "[conform]") {
    CHECK(conform::reentrancy_row([] { return std::vector<double>{1.0, 2.0}; }, 4).outcome == conform::Outcome::pass);
    int calls = 0;  // a function with state: the second serial call differs
    CHECK(conform::reentrancy_row([&] { return std::vector<double>{double(calls++ ? 1 : 0)}; }, 1).outcome ==
          conform::Outcome::fail);
}
