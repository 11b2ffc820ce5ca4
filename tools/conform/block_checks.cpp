// Conformance checks of the optional block interfaces (vfsim/cell_block.hpp, ABI 2.2): a law's
// block evaluation must give what its per-cell interface gives, since the kernel takes either
// (the block path when every law of a model has it, the per-cell path otherwise).
//
// For a Material: one 2D block of the plane-strain states (their in-plane F) and one 3D block of
// all states, at eigen_load 1 and 0.5, against stress() point by point: S in Voigt order and the
// Voigt tangent D(p, q) = C(pair p, pair q), to 1e-12·M·max(1, |F|²) (the law may sum in
// another order; the shipped laws agree bit for bit); and a block with one refused point (det F
// < 0) returns Status::inadmissible. A law with the plane-strain block with S_zz (ABI 2.3): S_zz
// against stress() and stress()'s S_xz = S_yz = 0 to the same bound, S and D identical to its
// stress_cells (with and without a tangent), the same refusal; and it must be a MaterialBlock.
// A NaN difference counts as a failure. For a Viscosity: blocks of in-plane and 3D
// rates against stress() to 1e-12·M_v·r0 (σ_v) and 1e-12·M_v (D); a NaN rate is refused.
#include "conform/checks.hpp"

namespace vfsim::conform {

namespace {

/// max(worst, d) where a NaN d counts as the worst possible (a block that leaves an output
/// unwritten, or writes NaN, must not pass as agreeing).
double worse(double worst, double d) { return d <= worst ? worst : (std::isnan(d) ? INFINITY : d); }

/// A material block's input: the states' F (in-plane blocks in 2D) and fresh histories.
template <int Dim>
struct BlockStates {
    std::vector<double> F, h, h_new;
    std::vector<int> offset;
    MaterialCells<Dim> in;
    BlockStates(const Material& m, const std::vector<Mat3>& Fs, double load) {
        const int n = static_cast<int>(Fs.size());
        F.resize(static_cast<size_t>(n) * Dim * Dim);
        for (int k = 0; k < n; ++k)
            for (int i = 0; i < Dim; ++i)
                for (int J = 0; J < Dim; ++J) F[Dim * Dim * k + Dim * i + J] = Fs[k](i, J);
        const int hs = std::max(m.history_size(), 0);
        h.resize(static_cast<size_t>(n) * hs), h_new.resize(h.size()), offset.resize(n);
        for (int k = 0; k < n; ++k) {
            offset[k] = hs * k;
            if (hs) m.initial_history(h.data() + offset[k]);
        }
        in.n = n;
        in.eigen_load = load;
        in.F = F.data();
        if (hs) in.history = h.data(), in.history_new = h_new.data(), in.history_offset = offset.data();
    }
    BlockStates(const BlockStates&) = delete;  // `in` points into the vectors
};

/// stress() of point k with a fresh history; false if it refuses the state.
bool point_stress(const Material& m, const Mat3& F, double load, Mat3& S, Tensor4* C) {
    StressPoint p{F, load};
    const int hs = std::max(m.history_size(), 0);
    std::vector<double> h(static_cast<size_t>(hs)), h_new(h.size());
    if (hs) {
        m.initial_history(h.data());
        p.history = h.data(), p.history_new = h_new.data();
    }
    return m.stress(p, S, C) == Status::ok;
}

/// Worst |block − per cell| / (M max(1, |F|²)) over the states (INFINITY on a status that differs).
template <int Dim>
double material_block_error(const Material& m, const MaterialBlock& b, const std::vector<Mat3>& Fs, double load,
                            double M) {
    constexpr int nv = voigt_size<Dim>();
    constexpr auto pr = voigt_pairs<Dim>();
    const int n = static_cast<int>(Fs.size());
    BlockStates<Dim> st(m, Fs, load);
    std::vector<double> S(static_cast<size_t>(n) * nv, NAN), C(static_cast<size_t>(n) * nv * nv, NAN);
    CellStresses<Dim> out;
    out.S = S.data();
    out.C = C.data();
    if (b.stress_cells(st.in, out) != Status::ok) return INFINITY;
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        Mat3 Sk;
        Tensor4 Ck;
        if (!point_stress(m, Fs[k], load, Sk, &Ck)) return INFINITY;
        const double scale = M * std::max(1.0, Fs[k].squaredNorm());
        for (int p1 = 0; p1 < nv; ++p1) {
            worst = worse(worst, std::abs(S[nv * k + p1] - Sk(pr[p1][0], pr[p1][1])) / scale);
            for (int q = 0; q < nv; ++q)
                worst = worse(worst, std::abs(C[nv * nv * k + nv * p1 + q] -
                                              Ck(3 * pr[p1][0] + pr[p1][1], 3 * pr[q][0] + pr[q][1])) /
                                         scale);
        }
    }
    return worst;
}

/// The plane-strain block with S_zz (ABI 2.3) at the states: worst |S_zz − stress() S_zz| and
/// |stress() S_xz|, |S_yz| (the kernel takes them as zero), over M max(1, |F|²); and worst
/// |S, C − MaterialBlock::stress_cells| and |S, S_zz with a tangent − without| (absolute: they
/// must agree exactly). INFINITY on a status that differs.
std::pair<double, double> plane_strain_zz_error(const Material& m, const MaterialBlock& b, const PlaneStrainBlock& z,
                                                const std::vector<Mat3>& Fs, double load, double M) {
    const size_t n = Fs.size();
    std::vector<double> S(3 * n, NAN), C(9 * n, NAN), Sz(3 * n, NAN), Cz(9 * n, NAN), zz(n, NAN), S0(3 * n, NAN),
        zz0(n, NAN);
    CellStresses<2> out, outz, out0;
    out.S = S.data(), out.C = C.data(), outz.S = Sz.data(), outz.C = Cz.data(), out0.S = S0.data();
    BlockStates<2> st(m, Fs, load), stz(m, Fs, load), st0(m, Fs, load);
    if (b.stress_cells(st.in, out) != Status::ok || z.stress_cells_zz(stz.in, outz, zz.data()) != Status::ok ||
        z.stress_cells_zz(st0.in, out0, zz0.data()) != Status::ok)
        return {INFINITY, INFINITY};
    double worst_zz = 0, worst_same = 0;
    for (size_t k = 0; k < n; ++k) {
        Mat3 Sk;
        if (!point_stress(m, Fs[k], load, Sk, nullptr)) return {INFINITY, INFINITY};
        const double scale = M * std::max(1.0, Fs[k].squaredNorm());
        worst_zz = worse(worst_zz, std::abs(zz[k] - Sk(2, 2)) / scale);
        worst_zz = worse(worst_zz, std::max(std::abs(Sk(0, 2)), std::abs(Sk(1, 2))) / scale);
        worst_same = worse(worst_same, std::abs(zz0[k] - zz[k]));
    }
    for (size_t i = 0; i < S.size(); ++i) {
        worst_same = worse(worst_same, std::abs(S[i] - Sz[i]));
        worst_same = worse(worst_same, std::abs(S0[i] - Sz[i]));
    }
    for (size_t i = 0; i < C.size(); ++i) worst_same = worse(worst_same, std::abs(C[i] - Cz[i]));
    return {worst_zz, worst_same};
}

/// The states with point 1 reflected (det F < 0), for the refusal checks.
std::vector<Mat3> with_reflected_point(std::vector<Mat3> Fs) {
    Fs[1].row(0) = -Fs[1].row(0);
    return Fs;
}

/// The block's status with point 1 of Fs reflected.
template <int Dim>
Status refused_block(const Material& m, const MaterialBlock& b, const std::vector<Mat3>& Fs) {
    BlockStates<Dim> st(m, with_reflected_point(Fs), 1.0);
    std::vector<double> S(Fs.size() * voigt_size<Dim>());
    CellStresses<Dim> out;
    out.S = S.data();
    return b.stress_cells(st.in, out);
}

/// stress_cells_zz's status with point 1 of Fs reflected.
Status refused_plane_strain_zz(const Material& m, const PlaneStrainBlock& z, const std::vector<Mat3>& Fs) {
    BlockStates<2> st(m, with_reflected_point(Fs), 1.0);
    std::vector<double> S(3 * Fs.size()), zz(Fs.size());
    CellStresses<2> out;
    out.S = S.data();
    return z.stress_cells_zz(st.in, out, zz.data());
}

/// Worst |block − per cell| of σ_v / (M r0) and of D / M over the rates.
template <int Dim>
double viscosity_block_error(const Viscosity& m, const ViscosityBlock& b, const std::vector<Mat3>& rates, double M,
                             double r0) {
    constexpr int nv = voigt_size<Dim>();
    constexpr auto pr = voigt_pairs<Dim>();
    const int n = static_cast<int>(rates.size());
    std::vector<double> r(static_cast<size_t>(n) * nv), S(r.size(), NAN), D(static_cast<size_t>(n) * nv * nv, NAN);
    for (int k = 0; k < n; ++k)
        for (int p = 0; p < nv; ++p) r[nv * k + p] = rates[k](pr[p][0], pr[p][1]);
    RateCells<Dim> in;
    in.n = n;
    in.rate = r.data();
    CellStresses<Dim> out;
    out.S = S.data();
    out.C = D.data();
    if (b.stress_cells(in, out) != Status::ok) return INFINITY;
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        Mat3 s;
        Tensor4 Dk;
        if (m.stress(rates[k], s, &Dk) != Status::ok) return INFINITY;
        for (int p = 0; p < nv; ++p) {
            worst = worse(worst, std::abs(S[nv * k + p] - s(pr[p][0], pr[p][1])) / (M * r0));
            for (int q = 0; q < nv; ++q)
                worst = worse(
                    worst,
                    std::abs(D[nv * nv * k + nv * p + q] - Dk(3 * pr[p][0] + pr[p][1], 3 * pr[q][0] + pr[q][1])) / M);
        }
    }
    return worst;
}

}  // namespace

void check_material_block(const Material& m, const std::vector<Mat3>& states, double M, std::vector<CheckResult>& out) {
    const auto* b = dynamic_cast<const MaterialBlock*>(&m);
    const auto* z = dynamic_cast<const PlaneStrainBlock*>(&m);
    if (!b) {
        if (z)  // the kernel ignores it then: a plugin author meant it to be used
            out.push_back(row("PlaneStrainBlock comes with MaterialBlock", "both or neither",
                              "PlaneStrainBlock without MaterialBlock (never used)", false));
        out.push_back(
            not_applicable("block = per cell (ABI 2.2 MaterialBlock)", "the law has only the per-cell interface"));
        return;
    }
    // The plane-strain states (F_iz = F_zi = 0 and F_zz = 1 to round-off), embedded exactly.
    std::vector<Mat3> plane;
    for (Mat3 F : states)
        if (std::abs(F(2, 2) - 1.0) < 1e-12 && F.row(2).head<2>().isZero(1e-12) && F.col(2).head<2>().isZero(1e-12)) {
            F.row(2).setZero();
            F.col(2).setZero();
            F(2, 2) = 1.0;
            plane.push_back(F);
        }
    double e2 = 0, e3 = 0;
    for (double load : {1.0, 0.5}) {
        e2 = worse(e2, material_block_error<2>(m, *b, plane, load, M));
        e3 = worse(e3, material_block_error<3>(m, *b, states, load, M));
    }
    out.push_back(row("block = per cell, plane strain (S, C)", "max|d| <= 1e-12 M|F|^2",
                      sci(e2) + " (" + std::to_string(plane.size()) + " states)", e2 <= 1e-12));
    out.push_back(row("block = per cell, 3D (S, C)", "max|d| <= 1e-12 M|F|^2",
                      sci(e3) + " (" + std::to_string(states.size()) + " states)", e3 <= 1e-12));
    const Status s2 = refused_block<2>(m, *b, plane), s3 = refused_block<3>(m, *b, states);
    out.push_back(row("block with a point J < 0 -> Status::inadmissible", "2D and 3D",
                      std::string(status_name(s2)) + ", " + status_name(s3),
                      s2 == Status::inadmissible && s3 == Status::inadmissible));
    if (!z) {
        out.push_back(not_applicable("plane-strain block S_zz = per cell (ABI 2.3 PlaneStrainBlock)",
                                     "the law has no plane-strain block with S_zz"));
        return;
    }
    double ez = 0, es = 0;
    for (double load : {1.0, 0.5}) {
        const auto [zz, same] = plane_strain_zz_error(m, *b, *z, plane, load, M);
        ez = worse(ez, zz), es = worse(es, same);
    }
    out.push_back(row("plane-strain block S_zz = per cell S_zz, S_xz = S_yz = 0", "max|d| <= 1e-12 M|F|^2",
                      sci(ez) + " (" + std::to_string(plane.size()) + " states)", ez <= 1e-12));
    out.push_back(
        row("plane-strain block with S_zz: S, C = stress_cells (C null too)", "max|d| = 0", sci(es), es == 0));
    const Status sz = refused_plane_strain_zz(m, *z, plane);
    out.push_back(row("plane-strain block with S_zz, a point J < 0 -> Status::inadmissible", "2D", status_name(sz),
                      sz == Status::inadmissible));
}

void check_viscosity_block(const Viscosity& m, const std::vector<Mat3>& rates, double M, double r0,
                           std::vector<CheckResult>& out) {
    const auto* b = dynamic_cast<const ViscosityBlock*>(&m);
    if (!b) {
        out.push_back(
            not_applicable("block = per cell (ABI 2.2 ViscosityBlock)", "the law has only the per-cell interface"));
        return;
    }
    std::vector<Mat3> plane;
    for (const Mat3& r : rates)
        if (r.row(2).isZero(0) && r.col(2).isZero(0)) plane.push_back(r);
    const double e2 = viscosity_block_error<2>(m, *b, plane, M, r0), e3 = viscosity_block_error<3>(m, *b, rates, M, r0);
    out.push_back(row("block = per cell, 2D (sigma_v, D)", "max|d| <= 1e-12 M_v r0, 1e-12 M_v",
                      sci(e2) + " (" + std::to_string(plane.size()) + " rates)", e2 <= 1e-12));
    out.push_back(row("block = per cell, 3D (sigma_v, D)", "max|d| <= 1e-12 M_v r0, 1e-12 M_v",
                      sci(e3) + " (" + std::to_string(rates.size()) + " rates)", e3 <= 1e-12));
    std::vector<double> r(3 * 4, 1.0), S(r.size());
    r[4] = NAN;
    RateCells<2> in;
    in.n = 4;
    in.rate = r.data();
    CellStresses<2> o;
    o.S = S.data();
    const Status s = b->stress_cells(in, o);
    out.push_back(
        row("block with a NaN rate -> Status::inadmissible", "2D", status_name(s), s == Status::inadmissible));
}

}  // namespace vfsim::conform
