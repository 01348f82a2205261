// The command-line contract (DESIGN.md): exit 0 on success, 1 on bad input with exactly one line
// "error: FILE: …", 2 on bad usage. Every file in tests/data/bad must be refused, every file in
// tests/data/good and assets/ accepted.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Run {
  int code;
  std::string out;  // stdout and stderr together
  std::string err;
};

Run run(const std::string& args) {
  const std::string err_file = std::filesystem::temp_directory_path() / ("matmesh-cli-" + std::to_string(::getpid()) + ".err");
  const std::string cmd = std::string(MATMESH_CLI) + " " + args + " 2>" + err_file;
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(p);
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  std::filesystem::remove(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, ss.str()};
}

int countLines(const std::string& s, const std::string& prefix) {
  int c = 0;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) c += line.rfind(prefix, 0) == 0;
  return c;
}

}  // namespace

TEST_CASE("cli: every bad input gives exit code 1 and one error line naming the file") {
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + "/bad")) {
    const std::string path = f.path().string();
    CAPTURE(path);
    const Run r = run("info '" + path + "'");
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    CHECK(countLines(r.err, "error: ") == 1);
    CHECK(r.err.find("error: " + path + ": ") == 0);
    ++files;
  }
  CHECK(files >= 15);
}

TEST_CASE("cli: good inputs and the shipped samples are valid; --json prints one object") {
  std::vector<std::string> paths;
  for (const char* dir : {MATMESH_ASSETS, MATMESH_TEST_DATA "/good"})
    for (const auto& f : std::filesystem::directory_iterator(dir))
      if (f.path().extension() != ".md") paths.push_back(f.path().string());
  CHECK(paths.size() >= 3);
  for (const auto& path : paths) {
    CAPTURE(path);
    const Run r = run("info --json '" + path + "'");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["regions"].size() >= 1);
    CHECK(j["area"].get<double>() > 0);
    for (const auto& reg : j["regions"]) {
      CHECK(reg.contains("holes"));
      CHECK(reg["bbox"].size() == 4);
      CHECK(reg["elements"].contains("line"));
    }
  }
}

TEST_CASE("cli: the plate sample reports its exact area") {
  const Run r = run(std::string("info --json ") + MATMESH_ASSETS + "/plate.json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  // 10 x 6 with corner fillets r = 1, a disc r = 1.2, a slot 2.5 long and 1.2 wide with round ends.
  const double pi = 3.14159265358979323846;
  const double exact = 60 - (4 - pi) - pi * 1.44 - (2.5 * 1.2 + pi * 0.36);
  CHECK(j["area"].get<double>() == doctest::Approx(exact).epsilon(1e-12));
  CHECK(j["regions"][0]["holes"] == 2);
}

TEST_CASE("cli: bad usage gives exit code 2, --help exit code 0") {
  CHECK(run("").code == 2);
  CHECK(run("frobnicate x").code == 2);
  CHECK(run("info").code == 2);
  CHECK(run("info --curve-tolerance -1 x.json").code == 2);
  const Run h = run("--help");
  CHECK(h.code == 0);
  CHECK(h.out.find("info") != std::string::npos);
  CHECK(run("info --help").code == 0);
}

TEST_CASE("cli: a missing file is an input error") {
  const Run r = run("info /nonexistent/shape.json");
  CHECK(r.code == 1);
  CHECK(r.err.find("error: /nonexistent/shape.json: cannot open") == 0);
}

TEST_CASE("cli: info on font glyphs and DXF drawings gives fontTools' and the exact areas within 1e-6") {
  // FILE REGIONS HOLES AREA lines written by the generators from independent sources.
  constexpr size_t kAnyHoles = ~size_t{0};  // the DXF list does not count holes
  struct Expect {
    std::string file;
    size_t regions, holes;
    double area;
  };
  std::vector<Expect> cases;
  std::ifstream glyphs(std::string(MATMESH_TEST_DATA) + "/svg/glyphs.txt");
  for (std::string line; std::getline(glyphs, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Expect e;
    in >> e.file >> e.regions >> e.holes >> e.area;
    e.file = std::string(MATMESH_TEST_DATA) + "/svg/" + e.file;
    cases.push_back(e);
  }
  const auto dxf =
      nlohmann::json::parse(std::ifstream(std::string(MATMESH_TEST_DATA) + "/dxf/expected.json"));
  for (const auto& [name, v] : dxf.items())
    if (v.contains("area") && v.contains("regions"))
      cases.push_back({std::string(MATMESH_TEST_DATA) + "/dxf/" + name, v["regions"].get<size_t>(),
                       v.value("holes", kAnyHoles), v["area"].get<double>()});
  REQUIRE(cases.size() >= 10);
  for (const auto& e : cases) {
    CAPTURE(e.file);
    const Run r = run("info --json '" + e.file + "'");
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["regions"].size() == e.regions);
    size_t holes = 0;
    for (const auto& reg : j["regions"]) holes += reg["holes"].get<size_t>();
    if (e.holes != kAnyHoles) CHECK(holes == e.holes);
    CHECK(j["area"].get<double>() == doctest::Approx(e.area).epsilon(1e-6));
  }
}

namespace {

// A fresh directory for one test's output files.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("matmesh-cli-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  size_t files() const {
    return std::distance(std::filesystem::directory_iterator(path), std::filesystem::directory_iterator());
  }
};

// `command` on every file of tests/data/bad (with `options` after it): exit code 1, one error line
// naming the file, and nothing written into `dir`.
void refusesBadInputs(const std::string& command, const std::string& options, const TempDir& dir) {
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + "/bad")) {
    const std::string path = f.path().string();
    CAPTURE(path);
    const Run r = run(command + " '" + path + "'" + options);
    CHECK(r.code == 1);
    CHECK(countLines(r.err, "error: ") == 1);
    CHECK(r.err.find("error: " + path + ": ") == 0);
    CHECK(dir.files() == 0);
    ++files;
  }
  CHECK(files >= 15);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("cli: mat writes the rectangle's medial axis as JSON and as SVG") {
  const TempDir dir("mat");
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  const Run r = run("mat " + input + " -o " + (dir.path / "rect.json").string());
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  const auto j = nlohmann::json::parse(slurp(dir.path / "rect.json"));
  CHECK(j["file"] == input);
  CHECK(j["threshold_angle"] == 170.0);
  CHECK(j["elements"].size() == 4);
  int corners = 0;
  for (const auto& p : j["branch_points"]) corners += p["kind"] == "convex_vertex";
  CHECK(corners == 4);
  // The 4 x 2 rectangle: four corner bisectors and the middle branch from (1, 1) to (3, 1) at r = 1.
  CHECK(j["branches"].size() == 5);
  CHECK(j["regions"].size() == 4);

  const Run s = run("mat " + input + " --threshold-angle 90 -o " + (dir.path / "rect.svg").string());
  REQUIRE(s.code == 0);
  const std::string svg = slurp(dir.path / "rect.svg");
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(dir.files() == 2);
}

TEST_CASE("cli: mat --samples full is the default, ends keeps two samples a branch, none drops them") {
  const TempDir dir("mat-samples");
  const std::string input = std::string(MATMESH_ASSETS) + "/cam.json";
  std::map<std::string, nlohmann::json> docs;
  for (const std::string option : {"", " --samples full", " --samples ends", " --samples none"}) {
    const std::string out = (dir.path / ("cam" + std::to_string(docs.size()) + ".json")).string();
    REQUIRE(run("mat " + input + option + " -o " + out).code == 0);
    docs[option] = nlohmann::json::parse(slurp(out));
  }
  CHECK(docs[""] == docs[" --samples full"]);
  REQUIRE(docs[""]["branches"].size() == docs[" --samples ends"]["branches"].size());
  for (size_t i = 0; i < docs[""]["branches"].size(); ++i) {
    const auto& full = docs[""]["branches"][i]["samples"];
    const auto& ends = docs[" --samples ends"]["branches"][i]["samples"];
    REQUIRE(ends.size() == 2);
    CHECK(ends[0] == full.front());
    CHECK(ends[1] == full.back());
    CHECK_FALSE(docs[" --samples none"]["branches"][i].contains("samples"));
  }
  CHECK(docs[""]["regions"] == docs[" --samples none"]["regions"]);
  CHECK(run("mat " + input + " --samples some -o " + (dir.path / "x.json").string()).code == 2);
  CHECK(dir.files() == 4);
}

TEST_CASE("cli: mat on bad input gives exit code 1, one error line naming the file, and writes nothing") {
  const TempDir dir("mat-bad");
  const std::string out = (dir.path / "out.json").string();
  refusesBadInputs("mat", " -o " + out, dir);
  const Run missing = run("mat /nonexistent/shape.json -o " + out);
  CHECK(missing.code == 1);
  CHECK(dir.files() == 0);
}

TEST_CASE("cli: mat with bad usage gives exit code 2 and writes nothing") {
  const TempDir dir("mat-usage");
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  CHECK(run("mat " + input).code == 2);  // no -o
  CHECK(run("mat -o " + (dir.path / "x.json").string()).code == 2);  // no input
  CHECK(run("mat " + input + " -o " + (dir.path / "x.png").string()).code == 2);
  CHECK(run("mat " + input + " -o " + (dir.path / "x.json").string() + " --threshold-angle 200").code == 2);
  CHECK(run("mat " + input + " -o " + (dir.path / "x.json").string() + " --curve-tolerance 0").code == 2);
  CHECK(dir.files() == 0);
  CHECK(run("mat --help").code == 0);
}

TEST_CASE("cli: mat of an unwritable output is an input error naming the output") {
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  const Run r = run("mat " + input + " -o /nonexistent/dir/out.json");
  CHECK(r.code == 1);
  CHECK(countLines(r.err, "error: ") == 1);
  CHECK(r.err.find("error: /nonexistent/dir/out.json: ") == 0);
}

TEST_CASE("cli: mesh with bad usage gives exit code 2 and writes nothing") {
  const TempDir dir("mesh-usage");
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  const std::string out = " -o " + (dir.path / "x.msh").string();
  CHECK(run("mesh " + input).code == 2);  // no -o
  CHECK(run("mesh" + out).code == 2);     // no input
  CHECK(run("mesh " + input + " -o " + (dir.path / "x.png").string()).code == 2);
  for (const char* bad :
       {"--size 0", "--size -1", "--max-size -1", "--threshold-angle 200", "--max-aspect 0.5",
        "--short-branch -1", "--smooth -1", "--smooth 1.5", "--refine-near x", "--refine-near 1:a",
        "--refine-near -1", "--refine-factor 1", "--refine-factor 0", "--msh-version 3.0",
        "--curve-tolerance 0", "--stats x.txt", "--frobnicate"}) {
    CAPTURE(bad);
    const Run r = run("mesh " + input + out + " " + bad);
    CHECK(r.code == 2);
    CHECK(countLines(r.err, "error: ") == 0);  // a usage message, not an input error
  }
  CHECK(dir.files() == 0);
  const Run h = run("mesh --help");
  CHECK(h.code == 0);
  CHECK(h.out.find("--refine-near") != std::string::npos);
}

TEST_CASE("cli: mesh on bad input gives exit code 1, one error line naming the file, and writes nothing") {
  const TempDir dir("mesh-bad");
  const std::string out = (dir.path / "out.msh").string(), stats = (dir.path / "stats.json").string();
  refusesBadInputs("mesh", " -o " + out + " --stats " + stats, dir);
  CHECK(run("mesh /nonexistent/shape.json -o " + out).code == 1);
  // A refinement target the shape does not have: the rectangle has no hole 3 and its outer loop no
  // element 9.
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  for (const char* target : {"3", "0:9"}) {
    CAPTURE(target);
    const Run r = run("mesh " + input + " -o " + out + " --stats " + stats + " --refine-near " + target);
    CHECK(r.code == 1);
    CHECK(countLines(r.err, "error: ") == 1);
    CHECK(r.err.find("error: " + input + ": --refine-near " + target + ": ") == 0);
  }
  CHECK(dir.files() == 0);
}

// Needs the decomposition, the mesh and the writers (decompose.hpp, mesh.hpp, mesh_io.hpp).
TEST_CASE("cli: mesh writes the rectangle's mesh and its stats, the same bytes every time") {
  const TempDir dir("mesh");
  const std::string input = std::string(MATMESH_ASSETS) + "/rectangle.json";
  const Run r = run("mesh " + input + " -o " + (dir.path / "rect.msh").string() + " --stats " +
                    (dir.path / "stats.json").string());
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(dir.files() == 2);
  const auto s = nlohmann::json::parse(slurp(dir.path / "stats.json"));
  for (const char* key :
       {"nodes", "triangles", "min_angle_deg", "max_angle_deg", "mean_radius_ratio", "min_radius_ratio",
        "mesh_area", "domain_area", "subdomains", "branch_points", "rules", "seconds", "regions"})
    CHECK_MESSAGE(s.contains(key), key);
  CHECK(s["nodes"].get<int>() > 0);
  CHECK(s["triangles"].get<int>() > 0);
  CHECK(s["domain_area"].get<double>() == doctest::Approx(8.0).epsilon(1e-12));
  CHECK(s["mesh_area"].get<double>() == doctest::Approx(8.0).epsilon(1e-9));
  CHECK(s["min_angle_deg"].get<double>() > 0);
  CHECK(s["max_angle_deg"].get<double>() < 180);
  CHECK(s["min_radius_ratio"].get<double>() <= s["mean_radius_ratio"].get<double>());
  const auto& sub = s["subdomains"];
  CHECK(sub["count"].get<int>() == sub["by_sides"]["3"].get<int>() + sub["by_sides"]["4"].get<int>());
  CHECK(s["branch_points"]["convex_vertex"] == 4);
  for (const char* key : {"merged_short_branches", "merged_narrow_triangles", "joined_short_elements",
                          "removed_reflex_regions", "killed_short_branches"})
    CHECK_MESSAGE(s["rules"].contains(key), key);
  for (const char* stage : {"read", "prepare", "mat", "decompose", "mesh", "write"})
    CHECK_MESSAGE(s["seconds"][stage].get<double>() >= 0, stage);
  REQUIRE(s["regions"].size() == 1);
  CHECK(s["regions"][0]["triangles"] == s["triangles"]);

  const Run again = run("mesh " + input + " -o " + (dir.path / "again.msh").string());
  REQUIRE(again.code == 0);
  CHECK(slurp(dir.path / "again.msh") == slurp(dir.path / "rect.msh"));

  const Run coarse =
      run("mesh " + input + " --coarse --msh-version 2.2 -o " + (dir.path / "coarse.msh").string() +
          " --stats " + (dir.path / "coarse.json").string());
  REQUIRE(coarse.code == 0);
  const auto c = nlohmann::json::parse(slurp(dir.path / "coarse.json"));
  CHECK(c["coarse"] == true);
  CHECK(c["triangles"].get<int>() + c["quadrilaterals"].get<int>() == c["subdomains"]["count"].get<int>());
}
