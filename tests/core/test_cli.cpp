// The command-line contract (DESIGN.md): exit 0 on success, 1 on bad input with exactly one line
// "error: FILE: …", 2 on bad usage. Every file in tests/data/bad must be refused, every file in
// tests/data/good and assets/ accepted.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

TEST_CASE("cli: mat on bad input gives exit code 1, one error line naming the file, and writes nothing") {
  const TempDir dir("mat-bad");
  const std::string out = (dir.path / "out.json").string();
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(MATMESH_TEST_DATA) + "/bad")) {
    const std::string path = f.path().string();
    CAPTURE(path);
    const Run r = run("mat '" + path + "' -o " + out);
    CHECK(r.code == 1);
    CHECK(countLines(r.err, "error: ") == 1);
    CHECK(r.err.find("error: " + path + ": ") == 0);
    CHECK(dir.files() == 0);
    ++files;
  }
  CHECK(files >= 15);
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
