// `matmesh mesh INPUT -o OUTPUT`: the product's main job (DESIGN.md, "Contracts"; README, "matmesh
// mesh"): every region of a file through the whole pipeline — medial axis (Gursoy & Patrikalakis section
// 3), subdomains (4.2.1, 4.2.2), fine triangle mesh or coarse mesh (4.2.3, 4.2.4) — written in the format
// of the output's extension, and on request the figures of the run (--stats) as JSON.
#include "commands.hpp"

#include <matmesh/mesh_io.hpp>
#include <matmesh/pipeline.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <map>
#include <regex>

namespace matmesh::cli {
namespace {

using nlohmann::json;

struct MeshOptions {
  std::string input, output, stats;
  pipeline::Params params;
  std::vector<std::string> refine_near;  // LOOP[:ELEMENT]
  double refine_factor = RefineTarget{}.factor;
  std::string msh_version = io::MeshWriteOptions{}.msh_version;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

const std::regex kLoopElement(R"((\d{1,9})(?::(\d{1,9}))?)");

RefineTarget refineTarget(const std::string& text, double factor) {
  std::smatch m;
  std::regex_match(text, m, kLoopElement);  // the option's validator has accepted it
  RefineTarget t;
  t.loop = std::stoi(m[1].str());
  t.element = m[2].matched ? std::stoi(m[2].str()) : -1;
  t.factor = factor;
  return t;
}

// A refinement target must name a loop (and element) of some region: the shapes the axis saw, numbered
// as `matmesh mat` numbers them. Returns the problem, or "".
std::string unknownTarget(const pipeline::Result& r, const RefineTarget& t) {
  for (const pipeline::Region& region : r.regions) {
    const Shape& s = region.shape;
    if (t.loop > static_cast<int>(s.holes.size())) continue;
    const Loop& loop = t.loop == 0 ? s.outer : s.holes[t.loop - 1];
    if (t.element < static_cast<int>(loop.elements.size())) return "";
  }
  const std::string loop = t.loop == 0 ? "outer loop" : "hole " + std::to_string(t.loop);
  return t.element < 0 ? "no region has a " + loop
                       : "no region has an element " + std::to_string(t.element) + " in its " + loop;
}

// The figures of one region or, summed, of the file. Angles and radius ratios are the fine mesh's; a
// coarse mesh reports its cells instead.
struct Figures {
  size_t nodes = 0, triangles = 0, quadrilaterals = 0;
  double min_angle = std::numeric_limits<double>::infinity(), max_angle = 0.0;
  double ratio_sum = 0.0, min_ratio = std::numeric_limits<double>::infinity();
  double mesh_area = 0.0, domain_area = 0.0;
  int subdomains = 0;
  std::map<int, int> by_sides;         // 3 and 4; any other count shows up as itself
  std::array<int, 5> branch_points{};  // by BranchPoint::Kind
  RuleCounts rules;

  void add(const pipeline::Region& region, bool coarse) {
    domain_area += region.input.area();
    for (const BranchPoint& p : region.axis.branch_points) ++branch_points[static_cast<size_t>(p.kind)];
    by_sides.try_emplace(3, 0);
    by_sides.try_emplace(4, 0);
    for (const Subdomain& s : region.decomposition.subdomains) {
      ++subdomains;
      ++by_sides[s.sides];
    }
    const RuleCounts& c = region.decomposition.rules;
    rules.merged_short_branches += c.merged_short_branches;
    rules.merged_narrow_triangles += c.merged_narrow_triangles;
    rules.joined_short_elements += c.joined_short_elements;
    rules.removed_reflex_regions += c.removed_reflex_regions;
    rules.killed_short_branches += c.killed_short_branches;
    if (coarse) {
      nodes += region.coarse.nodes.size();
      for (const auto& cell : region.coarse.cells) (cell.size() == 6 ? triangles : quadrilaterals) += 1;
      return;
    }
    const MeshQuality q = meshQuality(region.mesh);
    nodes += q.nodes;
    triangles += q.triangles;
    mesh_area += q.area;
    if (q.triangles == 0) return;
    min_angle = std::min(min_angle, q.min_angle_deg);
    max_angle = std::max(max_angle, q.max_angle_deg);
    ratio_sum += q.mean_radius_ratio * static_cast<double>(q.triangles);
    min_ratio = std::min(min_ratio, q.min_radius_ratio);
  }

  json toJson(bool coarse) const {
    const bool measured = !coarse && triangles > 0;
    auto orNull = [&](double v) { return measured ? json(v) : json(nullptr); };
    json sides = json::object();
    for (const auto& [n, count] : by_sides) sides[std::to_string(n)] = count;
    json j{{"nodes", nodes},
           {"triangles", triangles},
           {"min_angle_deg", orNull(min_angle)},
           {"max_angle_deg", orNull(max_angle)},
           {"mean_radius_ratio", orNull(measured ? ratio_sum / static_cast<double>(triangles) : 0.0)},
           {"min_radius_ratio", orNull(min_ratio)},
           {"mesh_area", coarse ? json(nullptr) : json(mesh_area)},
           {"domain_area", domain_area},
           {"subdomains", {{"count", subdomains}, {"by_sides", sides}}},
           {"branch_points",
            {{"initial", branch_points[static_cast<size_t>(BranchPoint::Kind::Initial)]},
             {"intermediate", branch_points[static_cast<size_t>(BranchPoint::Kind::Intermediate)]},
             {"final", branch_points[static_cast<size_t>(BranchPoint::Kind::Final)]},
             {"convex_vertex", branch_points[static_cast<size_t>(BranchPoint::Kind::ConvexVertex)]},
             {"boundary_vertex", branch_points[static_cast<size_t>(BranchPoint::Kind::BoundaryVertex)]}}},
           {"rules",
            {{"merged_short_branches", rules.merged_short_branches},
             {"merged_narrow_triangles", rules.merged_narrow_triangles},
             {"joined_short_elements", rules.joined_short_elements},
             {"removed_reflex_regions", rules.removed_reflex_regions},
             {"killed_short_branches", rules.killed_short_branches}}}};
    if (coarse) j["quadrilaterals"] = quadrilaterals;
    return j;
  }
};

json seconds(const pipeline::StageSeconds& s) {
  return {
      {"read", s.read}, {"prepare", s.prepare}, {"mat", s.mat}, {"decompose", s.decompose}, {"mesh", s.mesh}};
}

// The --stats document; seconds.write is filled in once the mesh is written.
json stats(const MeshOptions& o, const pipeline::Result& r) {
  const bool coarse = o.params.output.coarse;
  Figures total;
  json regions = json::array();
  for (const pipeline::Region& region : r.regions) {
    Figures f;
    f.add(region, coarse);
    total.add(region, coarse);
    json j = f.toJson(coarse);
    j["seconds"] = seconds(region.seconds);
    j["seconds"].erase("read");
    regions.push_back(std::move(j));
  }
  json j = total.toJson(coarse);
  j["file"] = o.input;
  j["output"] = o.output;
  j["coarse"] = coarse;
  j["seconds"] = seconds(r.seconds);
  j["regions"] = std::move(regions);
  return j;
}

// Everything is computed before the output is touched, and the stats are written only once the mesh is.
void runMesh(MeshOptions o) {
  for (const std::string& t : o.refine_near) o.params.mesh.refine.push_back(refineTarget(t, o.refine_factor));
  // The refinement targets are checked against the prepared regions before anything is meshed.
  pipeline::Params prepare = o.params;
  prepare.until = pipeline::Stage::Prepare;
  pipeline::Result r = pipeline::run({o.input}, prepare);
  for (size_t i = 0; i < o.params.mesh.refine.size() && r.ok(); ++i)
    if (const std::string why = unknownTarget(r, o.params.mesh.refine[i]); !why.empty()) {
      const std::string what = "--refine-near " + o.refine_near[i] + ": " + why;
      r.error = pipeline::Error{pipeline::Stage::Mesh, o.input, -1, what, o.input + ": " + what};
    }
  if (r.ok()) r = pipeline::rerun(std::move(r), o.params);
  if (!report(r)) return;
  json figures = stats(o, r);
  const io::MeshWriteOptions write{o.msh_version, o.input};
  const auto t0 = std::chrono::steady_clock::now();
  if (o.params.output.coarse) {
    std::vector<CoarseMesh> meshes;
    for (pipeline::Region& region : r.regions) meshes.push_back(std::move(region.coarse));
    io::writeCoarseMesh(o.output, meshes, write);
  } else {
    std::vector<Mesh> meshes;
    for (pipeline::Region& region : r.regions) meshes.push_back(std::move(region.mesh));
    io::writeMesh(o.output, meshes, write);
  }
  figures["seconds"]["write"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.stats.empty()) io::writeFile(o.stats, figures.dump(2) + "\n");
}

}  // namespace

void addMesh(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("mesh", "Mesh every region of a shape file (fine triangles or coarse subdomains)");
  auto o = std::make_shared<MeshOptions>();
  pipeline::Params& p = o->params;
  const CLI::Validator mesh_file(
      [](std::string& s) {
        return io::isMeshExtension(s) ? std::string()
                                      : "OUTPUT must end in .msh, .vtu, .obj, .node, .svg or .json";
      },
      "OUTPUT.msh|.vtu|.obj|.node|.svg|.json");
  const CLI::Validator json_file(
      [](std::string& s) {
        return endsWith(s, ".json") ? std::string() : "the stats file must end in .json";
      },
      "FILE.json");
  const CLI::Validator loop_element(
      [](std::string& s) {
        return std::regex_match(s, kLoopElement)
                   ? std::string()
                   : "expected LOOP or LOOP:ELEMENT (0 the outer loop, k hole k)";
      },
      "LOOP[:ELEMENT]");
  const CLI::Validator below_one(
      [](std::string& s) {
        const double f = std::strtod(s.c_str(), nullptr);
        return f > 0 && f < 1 ? std::string() : "the refinement factor must lie between 0 and 1";
      },
      "(0, 1)");
  constexpr double kHuge = std::numeric_limits<double>::max();
  cmd->add_option("INPUT", o->input, "Shape file (.svg, .dxf, .poly, .json)")->required();
  cmd->add_option("-o,--output", o->output, "Output mesh; the extension picks the format")
      ->required()
      ->check(mesh_file);
  cmd->add_option("--size", p.mesh.size, "Node spacing as a fraction F of the radius function")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-size", p.mesh.max_size, "Absolute upper bound H on the edge length (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threshold-angle", p.mat.threshold_angle_deg,
                  "Threshold angle TA in degrees: convex vertices up to TA (material angle) get an MA branch")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--max-aspect", p.decompose.max_aspect,
                  "Aspect ratio AR above which a narrow triangular subdomain is reshaped or removed")
      ->capture_default_str()
      ->check(CLI::Range(1.0, kHuge));
  cmd->add_option("--short-branch", p.decompose.short_branch,
                  "Ratio R of branch length to its largest radius below which an MA branch is short")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--smooth", p.mesh.smooth, "Smoothing passes (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--refine-near", o->refine_near,
                  "Refine around boundary loop LOOP (0 the outer loop, k hole k) or one of its elements "
                  "(numbered from 0 as in `matmesh mat`), in every region; repeatable")
      ->check(loop_element);
  cmd->add_option("--refine-factor", o->refine_factor,
                  "Edge length near a --refine-near target, as a fraction of the mesh's there")
      ->capture_default_str()
      ->check(below_one);
  cmd->add_flag("--coarse", p.output.coarse,
                "Write the subdomains as second-order triangles and quadrilaterals instead");
  cmd->add_option("--msh-version", o->msh_version, "Gmsh file version of .msh output")
      ->capture_default_str()
      ->check(CLI::IsMember({"4.1", "2.2"}));
  cmd->add_option("--curve-tolerance", p.prepare.tolerances.curve,
                  "Curve approximation tolerance, relative to the bounding-box diagonal")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stats", o->stats, "Write the figures of the run (counts, quality, times) as JSON")
      ->check(json_file);
  cmd->callback([o] { reportingErrors(o->input, [&] { runMesh(*o); }); });
}

}  // namespace matmesh::cli
