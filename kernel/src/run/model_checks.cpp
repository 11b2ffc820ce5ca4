#include "run/model_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include <Eigen/Dense>

#include <vfsim/error.hpp>

#include "run/model.hpp"

namespace vfsim {

namespace {

std::string position(const Vec3& x, int dim) {
    std::ostringstream s;
    s.precision(6);
    s << "(" << x.x() << ", " << x.y();
    if (dim == 3) s << ", " << x.z();
    s << ") m";
    return s.str();
}

std::string node_list(const Mesh& mesh, const std::array<int, 4>& nodes, int count) {
    std::string s;
    for (int i = 0; i < count; ++i) s += (i ? ", " : "") + mesh.node_label(nodes[i]);
    return s;
}

/// Union–find over the nodes, joined through the cells: the connected parts of the mesh.
class Parts {
public:
    explicit Parts(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int a) {
        while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
        return a;
    }
    void join(int a, int b) { parent_[find(a)] = find(b); }

private:
    std::vector<int> parent_;
};

const char* motion_name(int dim, int axis) {
    static const char* names[] = {"translation in x", "translation in y", "translation in z"};
    (void)dim;
    return names[axis];
}

}  // namespace

void check_mesh_topology(const Mesh& mesh) {
    const int nc = mesh.nodes_per_cell();
    std::vector<char> held(mesh.nodes.size(), 0);
    std::map<std::array<int, 4>, int> seen;
    for (int c = 0; c < mesh.num_cells(); ++c) {
        std::array<int, 4> key = mesh.cells[c];
        for (int i = 0; i < nc; ++i) held[key[i]] = 1;
        std::sort(key.begin(), key.end());  // unused entries are -1 in every key alike
        auto [it, fresh] = seen.emplace(key, c);
        if (!fresh)
            throw Error("mesh '" + mesh.source + "': " + mesh.cell_name() + " " + mesh.cell_label(c) + " (nodes " +
                        node_list(mesh, mesh.cells[c], nc) + ") repeats " + mesh.cell_name() + " " +
                        mesh.cell_label(it->second) +
                        ": a cell given twice counts twice (double stiffness and mass there); remove one of them");
    }
    for (size_t n = 0; n < mesh.nodes.size(); ++n)
        if (!held[n])
            throw Error("mesh '" + mesh.source + "': node " + mesh.node_label(static_cast<int>(n)) + " at " +
                        position(mesh.nodes[n], mesh.dim) + " belongs to no " + mesh.cell_name() +
                        ": it would have no stiffness and no mass (a singular system); remove it from the mesh "
                        "(in Gmsh: mesh only the surfaces or volumes, or use Coherence)");
    std::map<std::pair<int, std::array<int, 3>>, int> facets;
    const int nf = mesh.nodes_per_facet();
    for (size_t f = 0; f < mesh.facets.size(); ++f) {
        std::array<int, 3> key = mesh.facets[f];
        std::sort(key.begin(), key.end());
        auto [it, fresh] = facets.emplace(std::make_pair(mesh.facet_tag[f], key), static_cast<int>(f));
        if (fresh) continue;
        std::string group = std::to_string(mesh.facet_tag[f]);
        for (const PhysicalGroup& g : mesh.groups)
            if (g.dim == mesh.dim - 1 && g.tag == mesh.facet_tag[f]) group = "'" + g.name + "'";
        std::string nodes;
        for (int i = 0; i < nf; ++i) nodes += (i ? ", " : "") + mesh.node_label(mesh.facets[f][i]);
        throw Error("mesh '" + mesh.source + "': the facet on nodes " + nodes + " is given twice in the group " +
                    group + ": a load or a law on that group would count it twice; remove one of them");
    }
}

void check_supports(const System& sys, const std::string& deck_file) {
    const Mesh& mesh = sys.mesh();
    const int dim = mesh.dim, nc = mesh.nodes_per_cell();
    Parts parts(static_cast<int>(mesh.nodes.size()));
    for (const auto& cell : mesh.cells)
        for (int i = 1; i < nc; ++i) parts.join(cell[0], cell[i]);
    std::map<int, std::vector<int>> nodes_of_part;
    for (int n = 0; n < static_cast<int>(mesh.nodes.size()); ++n) nodes_of_part[parts.find(n)].push_back(n);

    const int modes = dim == 3 ? 6 : 3;
    const auto& fixed = sys.constrained();
    for (const auto& [root, nodes] : nodes_of_part) {
        // Rigid motions about the part's centre, rotations scaled by its size so that every
        // column of A has the units of a displacement per unit motion.
        Vec3 lo = mesh.nodes[nodes[0]], hi = lo, centre = Vec3::Zero();
        for (int n : nodes) {
            lo = lo.cwiseMin(mesh.nodes[n]);
            hi = hi.cwiseMax(mesh.nodes[n]);
            centre += mesh.nodes[n];
        }
        centre /= static_cast<double>(nodes.size());
        const double size = std::max((hi - lo).norm(), 1e-300);
        std::vector<std::array<double, 6>> rows;
        for (int n : nodes) {
            const Vec3 r = (mesh.nodes[n] - centre) / size;
            for (int i = 0; i < dim; ++i) {
                if (!fixed[sys.dofs().dof(n, i)]) continue;
                std::array<double, 6> row{};
                row[i] = 1.0;  // translation i
                if (dim == 2) {
                    row[2] = i == 0 ? -r.y() : r.x();  // rotation about z: (−y, x)
                } else {
                    // rotation about axis k: e_k × r, component i
                    for (int k = 0; k < 3; ++k) {
                        const Vec3 w = Vec3::Unit(k).cross(r);
                        row[3 + k] = w[i];
                    }
                }
                rows.push_back(row);
            }
        }
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(std::max<size_t>(rows.size(), 1)), modes);
        for (size_t r = 0; r < rows.size(); ++r)
            for (int k = 0; k < modes; ++k) A(static_cast<Eigen::Index>(r), k) = rows[r][k];
        // Free motions: the null space of A. Pure translations are named; what else is free
        // is a rotation (about some point or axis, possibly with a translation).
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
        const auto& sv = svd.singularValues();
        const double tol = 1e-8 * std::max(sv.size() ? sv[0] : 0.0, 1.0);
        int nfree = modes - static_cast<int>(sv.size());
        for (Eigen::Index k = 0; k < sv.size(); ++k) nfree += sv[k] <= tol ? 1 : 0;
        std::vector<std::string> free;
        for (int i = 0; i < dim; ++i)
            if (A.col(i).norm() <= tol) free.push_back(motion_name(dim, i));
        const int rotations = nfree - static_cast<int>(free.size());
        if (rotations == 1) free.push_back(dim == 2 ? "a rotation in the x-y plane" : "a rotation");
        if (rotations > 1) free.push_back(std::to_string(rotations) + " rotations");
        if (free.empty()) continue;
        std::string motions;
        for (size_t i = 0; i < free.size(); ++i)
            motions += (i == 0 ? "" : i + 1 == free.size() ? " and " : ", ") + free[i];
        const bool whole = nodes.size() == mesh.nodes.size();
        throw Error(deck_file + ": the model can move as a rigid body: " +
                    (whole ? std::string("the mesh")
                           : "the part of the mesh that holds node " + mesh.node_label(nodes[0]) + " at " +
                                 position(mesh.nodes[nodes[0]], dim) + " (" + std::to_string(nodes.size()) + " of " +
                                 std::to_string(mesh.nodes.size()) + " nodes, not connected to the rest)") +
                    " is free in " + std::to_string(nfree) + " of its " + std::to_string(modes) + " rigid motions (" +
                    motions + "); a drifting body is not a result. " +
                    (rows.empty() ? "No [[dirichlet]] block fixes any of its nodes: add one, e.g. [[dirichlet]] "
                                    "facets = \"<clamped facet group>\""
                                  : "Fix more components (components = \"" + std::string(dim == 3 ? "xyz" : "xy") +
                                        "\") or more nodes in [[dirichlet]]") +
                    (whole ? "" : ", or join the part to the rest of the mesh"));
    }
}

bool all_nodes_fixed(const System& sys, const std::vector<int>& facets) {
    const auto& fixed = sys.constrained();
    const int dim = sys.dim();
    for (int f : facets)
        for (int n : sys.facets()[f].nodes()) {
            if (n < 0) continue;
            for (int i = 0; i < dim; ++i)
                if (!fixed[sys.dofs().dof(n, i)]) return false;
        }
    return true;
}

double residual_scale(System& sys) {
    const Vector u = Vector::Zero(sys.num_dofs());
    Vector R(sys.num_dofs());
    SparseMatrix J = sys.pattern();
    AssemblyRequest q;
    q.u = &u;
    q.load = 0.0;
    q.with_pressure = false;
    q.with_contact = false;
    if (!sys.assemble(q, R, &J).ok()) return INFINITY;  // the run reports the failing law itself
    double k = 0;
    const auto& fixed = sys.constrained();
    for (int d = 0; d < sys.num_dofs(); ++d)
        if (!fixed[d]) k = std::max(k, std::abs(J.coeff(d, d)));
    const Mesh& mesh = sys.mesh();
    Vec3 lo = mesh.nodes[0], hi = lo;
    for (const Vec3& x : mesh.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    return k * (hi - lo).norm();
}

std::vector<std::pair<std::string, std::string>> timeseries_columns(const Model& m) {
    std::vector<std::pair<std::string, std::string>> c = {{"t_s", "the kernel"}, {"newton_iterations", "the kernel"}};
    for (int k = 0; k < m.signals.size(); ++k) c.emplace_back(m.signals.spec(k).name, m.signals.publisher(k));
    for (const Probe& p : m.probes)
        for (const char* x : {"x", "y", "z"}) {
            if (x[0] == 'z' && m.system->dim() != 3) break;
            c.emplace_back(std::string("u_") + x + "_" + p.name + "_m", "[output] probes ('" + p.name + "')");
        }
    for (size_t i = 0; i < m.post.size(); ++i)
        for (const std::string& name : m.post[i]->columns()) c.emplace_back(name, m.post_context[i]);
    return c;
}

void check_timeseries_columns(const Model& m, const std::string& deck_file) {
    std::map<std::string, std::string> seen;
    for (const auto& [name, by] : timeseries_columns(m)) {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
            throw Error(deck_file + ": " + by + " writes the timeseries column '" + name +
                        "', which is not a valid name (non-empty, no comma, double quote or line break)");
        auto [it, fresh] = seen.emplace(name, by);
        if (!fresh)
            throw Error(deck_file + ": the timeseries column '" + name + "' would be written twice: by " + it->second +
                        " and by " + by + "; remove the repeated block or give it another name");
    }
}

}  // namespace vfsim
