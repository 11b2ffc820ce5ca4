// The pieces of checkpoint/restart on their own: the checkpoint file (round trip, refusal of
// damaged files), the resumable TimeseriesWriter, and KluSolver snapshot/restore.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include <vfsim/error.hpp>

#include "io/hash.hpp"
#include "io/timeseries.hpp"
#include "run/checkpoint.hpp"
#include "solve/klu_solver.hpp"

namespace fs = std::filesystem;
using namespace vfsim;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        static std::atomic<int> counter{0};
        path = fs::temp_directory_path() /
               ("vfsim_test_checkpoint_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const Vector& a, const Vector& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

Checkpoint sample() {
    Checkpoint c;
    c.deck_hash = 0x0123456789abcdefull, c.mesh_hash = 42;
    c.checkpoint_every = 500;
    c.step = 1234, c.t = 1234 * 1.25e-5;
    c.u = Vector::LinSpaced(7, -1e-4, 3e-4);
    c.v = Vector::Constant(7, -0.0);  // the sign of zero must survive too
    c.a = Vector::Constant(7, std::numeric_limits<double>::denorm_min());
    c.a[2] = std::numeric_limits<double>::quiet_NaN();
    c.u_static = Vector::LinSpaced(7, 0.0, 1e-4);
    c.pressures = {{0.0, 300.0, 1.0 / 3.0}, {}};
    c.signals = {0.1 + 0.2, std::numeric_limits<double>::quiet_NaN(), -0.0};
    c.newton_cache.factorised = true, c.newton_cache.refresh = false, c.newton_cache.factorisations = 99;
    c.klu.pivot_values = {1.0, 2.0, 3.0}, c.klu.last_values = {4.0, 5.0, 6.0}, c.klu.full = 2, c.klu.refactor = 97;
    c.contact_slopes = {0.0, 3.0e10, 1.25e-7};
    c.newton_iterations_total = 2468, c.cut_steps = 3;
    c.series_bytes = 1000, c.series_rows = 12, c.series_hash = 77;
    c.fields = {{0, 0.0, "fields/step_000000.vtu"}, {400, 400 * 1.25e-5, "fields/step_000400.vtu"}};
    c.summary = {{"status", std::string("running")},
                 {"area_m2", 6.878e-06},
                 {"static_load_steps", std::int64_t{30}},
                 {"flag", true}};
    c.coupling_states = {std::string("lag\0\x01", 5), ""};
    c.history = {1.5, -0.0, 1e-300};
    c.post_states = {"", std::string("\0binary\xff", 8)};
    return c;
}

}  // namespace

TEST_CASE("a checkpoint reads back bit for bit") {
    const Checkpoint c = sample();
    const Checkpoint r = decode_checkpoint(encode_checkpoint(c), "x.bin");
    CHECK(r.deck_hash == c.deck_hash);
    CHECK(r.mesh_hash == c.mesh_hash);
    CHECK(r.checkpoint_every == 500);
    CHECK(r.step == c.step);
    CHECK(same_bits(r.t, c.t));
    CHECK(same_bits(r.u, c.u));
    CHECK(same_bits(r.v, c.v));
    CHECK(same_bits(r.a, c.a));
    CHECK(same_bits(r.u_static, c.u_static));
    CHECK(r.pressures == c.pressures);
    REQUIRE(r.signals.size() == c.signals.size());
    for (size_t i = 0; i < c.signals.size(); ++i) CHECK(same_bits(r.signals[i], c.signals[i]));
    CHECK(r.newton_cache.factorised);
    CHECK_FALSE(r.newton_cache.refresh);
    CHECK(r.newton_cache.factorisations == 99);
    CHECK(r.klu.pivot_values == c.klu.pivot_values);
    CHECK(r.klu.last_values == c.klu.last_values);
    CHECK(r.klu.full == 2);
    CHECK(r.klu.refactor == 97);
    CHECK(r.contact_slopes == c.contact_slopes);
    CHECK(r.newton_iterations_total == 2468);
    CHECK(r.cut_steps == 3);
    CHECK(r.series_bytes == 1000);
    CHECK(r.series_rows == 12);
    CHECK(r.series_hash == 77);
    REQUIRE(r.fields.size() == 2);
    CHECK(r.fields[1].step == 400);
    CHECK(same_bits(r.fields[1].time, c.fields[1].time));
    CHECK(r.fields[1].file == "fields/step_000400.vtu");
    CHECK(r.summary == c.summary);
    CHECK(r.coupling_states == c.coupling_states);
    REQUIRE(r.history.size() == c.history.size());
    for (size_t i = 0; i < c.history.size(); ++i) CHECK(same_bits(r.history[i], c.history[i]));
    CHECK(r.post_states == c.post_states);
}

TEST_CASE("a damaged or foreign checkpoint is refused with a message") {
    const std::string good = encode_checkpoint(sample());
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(decode_checkpoint("hello", "f.bin"), Contains("not a vfsim checkpoint"));
    CHECK_THROWS_WITH(decode_checkpoint(good.substr(0, good.size() - 3), "f.bin"), Contains("truncated"));
    CHECK_THROWS_WITH(decode_checkpoint(good.substr(0, 20), "f.bin"), Contains("f.bin"));
    std::string flipped = good;
    flipped[good.size() / 2] ^= 0x10;
    CHECK_THROWS_WITH(decode_checkpoint(flipped, "f.bin"), Contains("checksum"));
    std::string newer = good;
    newer[8] = static_cast<char>(Checkpoint::format_version + 1);
    CHECK_THROWS_WITH(decode_checkpoint(newer, "f.bin"), Contains("format version"));
    std::string swapped = good;
    std::swap(swapped[12], swapped[15]);
    CHECK_THROWS_WITH(decode_checkpoint(swapped, "f.bin"), Contains("byte order"));
}

TEST_CASE("the mesh hash sees every part of the mesh") {
    Mesh m;
    m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    m.cells = {{0, 1, 2, -1}};
    m.cell_tag = {1};
    m.facets = {{0, 1, -1}};
    m.facet_tag = {2};
    m.groups = {{"body", 2, 1}, {"fixed", 1, 2}};
    const auto h = mesh_hash(m);
    Mesh n = m;
    n.source = "elsewhere.msh";  // where it came from is not what it is
    CHECK(mesh_hash(n) == h);
    n = m, n.nodes[2].x() = 1e-300;
    CHECK(mesh_hash(n) != h);
    n = m, n.cells[0] = {0, 2, 1, -1};
    CHECK(mesh_hash(n) != h);
    n = m, n.facet_tag[0] = 3;
    CHECK(mesh_hash(n) != h);
    n = m, n.groups[1].name = "fixe";
    CHECK(mesh_hash(n) != h);
}

TEST_CASE("a resumed timeseries equals the uninterrupted one byte for byte") {
    TempDir d;
    const std::vector<std::string> cols = {"t_s", "x_m"};
    const fs::path whole = d.path / "whole.csv", cut = d.path / "cut.csv";
    TimeseriesWriter a(whole, cols);
    std::uint64_t bytes_at_3 = 0, hash_at_3 = 0;
    {
        TimeseriesWriter b(cut, cols);
        for (int i = 0; i < 6; ++i) {
            const double row[2] = {i * 0.1, std::sin(i)};
            a.append(row);
            b.append(row);
            if (i == 3) {
                b.sync();  // what a checkpoint does; the rows after it are lost with the process
                bytes_at_3 = b.bytes(), hash_at_3 = b.digest();
            }
        }
    }  // destroyed without commit: cut.csv.partial stays
    const std::string prefix = slurp(d.path / "cut.csv.partial").substr(0, bytes_at_3);
    {
        Fnv1a64 h;
        h.bytes(prefix.data(), prefix.size());
        REQUIRE(h.digest() == hash_at_3);
    }
    TimeseriesWriter c(cut, cols, prefix, 4);
    for (int i = 4; i < 6; ++i) {
        const double row[2] = {i * 0.1, std::sin(i)};
        c.append(row);
    }
    CHECK(c.bytes() == a.bytes());
    CHECK(c.digest() == a.digest());
    CHECK(c.rows() == a.rows());
    a.commit();
    c.commit();
    CHECK(slurp(whole) == slurp(cut));
    CHECK_THROWS_WITH(TimeseriesWriter(d.path / "other.csv", {"t_s", "y_m"}, prefix, 4),
                      Catch::Matchers::Contains("header"));
}

TEST_CASE("a restored KLU state solves bit for bit as the original") {
    // A small nonsymmetric matrix whose pivot choice depends on its values.
    auto matrix = [](double s) {
        Eigen::SparseMatrix<double, Eigen::ColMajor, int> A(4, 4);
        std::vector<Eigen::Triplet<double>> t = {{0, 0, 1e-3 * s}, {1, 0, 2.0}, {0, 1, 3.0}, {1, 1, 1.0 + s},
                                                 {2, 1, 0.5},      {2, 2, 4.0}, {3, 2, 1.0}, {2, 3, 0.25 * s},
                                                 {3, 3, 5.0},      {0, 3, 1.0}, {3, 0, -1.0}};
        A.setFromTriplets(t.begin(), t.end());
        A.makeCompressed();
        return A;
    };
    auto J = matrix(1.0);
    KluSolver original;
    REQUIRE(original.factor(J));
    // Same pattern (the same object, as in a run), new values: a refactorisation with the old pivots.
    auto copy_values = [](auto& dst, const auto& src) {
        std::copy(src.valuePtr(), src.valuePtr() + src.nonZeros(), dst.valuePtr());
    };
    auto J1 = matrix(1.7);
    copy_values(J, J1);
    REQUIRE(original.factor(J));
    const KluSnapshot snap = original.snapshot();
    CHECK(snap.pivot_values.size() == static_cast<std::size_t>(J.nonZeros()));
    CHECK(snap.last_values.size() == static_cast<std::size_t>(J.nonZeros()));

    auto J_restart = matrix(0.0);  // the restarted process has its own matrix object
    KluSolver restored;
    restored.restore(J_restart, snap);
    Eigen::VectorXd b1 = Eigen::VectorXd::LinSpaced(4, 1.0, 2.0), b2 = b1;
    original.solve(b1);
    restored.solve(b2);
    CHECK(std::memcmp(b1.data(), b2.data(), sizeof(double) * 4) == 0);
    CHECK(restored.full_factorisations() == original.full_factorisations());
    CHECK(restored.refactorisations() == original.refactorisations());

    // and the next refactorisation is the same too
    auto J2 = matrix(2.3);
    copy_values(J, J2);
    copy_values(J_restart, J2);
    REQUIRE(original.factor(J));
    REQUIRE(restored.factor(J_restart));
    b1 = Eigen::VectorXd::Ones(4), b2 = b1;
    original.solve(b1);
    restored.solve(b2);
    CHECK(std::memcmp(b1.data(), b2.data(), sizeof(double) * 4) == 0);
}
