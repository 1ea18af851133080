// Hostile files given to the real tools: each run must end with exit code 2 within a second of
// the tool's start and a one-line message naming the file. The tools run under `timeout 10`, so a
// read that blocks (a FIFO) fails the test instead of hanging it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "core/atomic_file.h"
#include "tests/support/temp_tree.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct LimitedRun {
  int code;
  std::string output;
  double seconds;
};

LimitedRun RunLimited(const std::string& tool, const std::string& args) {
  const std::string cmd =
      "timeout 10 " + std::string(FT_BIN_DIR) + "/" + tool + " " + args + " 2>&1 </dev/null";
  const auto start = std::chrono::steady_clock::now();
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// The .npy header of `dict` (format 1.0, padded to 64 bytes).
std::string NpyHeader(const std::string& dict) {
  std::string h = dict;
  h.append((64 - (10 + h.size() + 1) % 64) % 64, ' ');
  h.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(h.size() & 0xff));
  out.push_back(static_cast<char>(h.size() >> 8));
  return out + h;
}

// A saved fuzz regression input (tests/fuzz/regressions/...).
std::string Regression(const char* name) {
  return ft::ReadFile(fs::path(FT_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / name);
}

struct Hostile {
  const char* id;
  const char* tool;  // generate-dataset or run-benchmark
  // makes the hostile file in `dir` and returns its path; `args` gets the tool's arguments
  std::function<fs::path(const fs::path& dir, std::string* args)> make;
  const char* message;
};

void PrintTo(const Hostile& c, std::ostream* os) { *os << c.id; }

// `run-benchmark score` with `gt` as --gt (and a missing --pred: --gt is read first)
std::string ScoreArgs(const fs::path& dir, const fs::path& gt) {
  return "score --gt '" + gt.string() + "' --pred '" + (dir / "pred.npy").string() + "' --json '" +
         (dir / "out.json").string() + "'";
}

fs::path Gt(const fs::path& dir, const std::string& bytes, std::string* args) {
  ft::WriteFileAtomic(dir / "gt.npy", bytes);
  *args = ScoreArgs(dir, dir / "gt.npy");
  return dir / "gt.npy";
}

fs::path Config(const fs::path& dir, const std::string& text, std::string* args) {
  ft::WriteFileAtomic(dir / "config.json", text);
  *args = "--out '" + (dir / "d").string() + "' --scenes 1 --config '" +
          (dir / "config.json").string() + "'";
  return dir / "config.json";
}

fs::path Mesh(const fs::path& dir, const char* name, const std::string& bytes, std::string* args) {
  fs::create_directories(dir / "meshes");
  ft::WriteFileAtomic(dir / "meshes" / name, bytes);
  *args = "--out '" + (dir / "d").string() + "' --scenes 1 --mesh-dir '" +
          (dir / "meshes").string() + "'";
  return dir / "meshes" / name;
}

const Hostile kCases[] = {
    {"npy_declares_1e12_elements", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       return Gt(
           d, NpyHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (1000000, 1000000), }"),
           a);
     },
     "exceeds the limit"},
    {"npy_truncated", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       return Gt(
           d,
           NpyHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 1, 16, 4, 4, 2), }") +
               std::string(100, '\0'),
           a);
     },
     "(truncated or padded file)"},
    {"npy_header_longer_than_the_file", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       return Gt(d, std::string("\x93NUMPY\x01\x00\x00\x10{'descr': '<f4'", 25), a);
     },
     "truncated header"},
    {"npy_big_endian", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       return Gt(d,
                 NpyHeader("{'descr': '>f4', 'fortran_order': False, 'shape': (1,), }") +
                     std::string(4, '\0'),
                 a);
     },
     "unsupported dtype '>f4'"},
    {"npy_fortran_order", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       return Gt(d,
                 NpyHeader("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }") +
                     std::string(16, '\0'),
                 a);
     },
     "fortran_order arrays are not supported"},
    {"npy_is_a_fifo", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       ::mkfifo((d / "gt.npy").c_str(), 0644);
       *a = ScoreArgs(d, d / "gt.npy");
       return d / "gt.npy";
     },
     "is a FIFO, expected a regular file"},
    {"npy_is_a_device", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       fs::create_symlink("/dev/zero", d / "gt.npy");
       *a = ScoreArgs(d, d / "gt.npy");
       return d / "gt.npy";
     },
     "is a character device, expected a regular file"},
    {"npy_symlink_loop", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       fs::create_symlink("gt.npy", d / "gt.npy");
       *a = ScoreArgs(d, d / "gt.npy");
       return d / "gt.npy";
     },
     "Too many levels of symbolic links"},
    {"json_nan_literal", "generate-dataset",
     [](const fs::path& d, std::string* a) { return Config(d, R"({"gravity": [0, 0, NaN]})", a); },
     "is not valid JSON"},
    {"json_infinity_literal", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Config(d, R"({"camera_jitter": Infinity})", a);
     },
     "is not valid JSON"},
    {"json_invalid_utf8", "generate-dataset",
     [](const fs::path& d, std::string* a) { return Config(d, "{\"name\": \"\xc3\x28\"}", a); },
     "ill-formed UTF-8"},
    {"json_nested_100000_deep", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Config(d, std::string(100000, '[') + std::string(100000, ']'), a);
     },
     "nested deeper than 256 levels"},
    {"config_velocity_1e9", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Config(d, R"({"velocity": {"min": [0, 0, 0], "max": [1e9, 0, 0]}})", a);
     },
     "velocity.max: expected each component within +-1000 m/s"},
    {"mesh_zero_faces", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n", a);
     },
     "points.obj"},
    {"mesh_nan_vertices", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "nan.obj",
                   "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n", a);
     },
     "nan.obj"},
    {"mesh_declares_1e8_vertices", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "huge.ply",
                   "ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\n"
                   "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
                   "vertex_indices\nend_header\n0 0 0\n",
                   a);
     },
     "declares 100000000 vertex elements"},
    {"mesh_declares_1e8_triangles", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "huge.stl", std::string(80, 'x') + std::string("\x00\xe1\xf5\x05", 4), a);
     },
     "declares 100000000 triangles"},
    // inputs the fuzzers found: assimp looped without end on the first and aborted the process
    // on the second; the third was an internal error (exit 1)
    {"mesh_ply_header_assimp_looped_on", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "hang.ply", Regression("mesh/assimp-ply-header-hang.bin").substr(1), a);
     },
     "PLY header line 5"},
    {"mesh_ply_faces_cut_short", "generate-dataset",
     [](const fs::path& d, std::string* a) {
       return Mesh(d, "cut.ply", Regression("mesh/assimp-ply-triangulate-abort.bin").substr(1), a);
     },
     "has no vertices"},
    {"manifest_field_of_another_type", "run-benchmark",
     [](const fs::path& d, std::string* a) {
       ft::WriteFileAtomic(d / "dataset.json", Regression("manifest/format-is-a-number.json"));
       *a = "--data '" + d.string() + "' --methods static --out '" + (d / "out").string() + "'";
       return d / "dataset.json";
     },
     "is not a futuretracks dataset manifest"},
};

// The seconds `tool --version` takes: the start of the process (loading its libraries, LibTorch
// among them), which on a loaded machine alone can exceed a second.
double StartupSeconds(const std::string& tool) {
  static std::map<std::string, double> seconds;
  if (!seconds.count(tool)) seconds[tool] = RunLimited(tool, "--version").seconds;
  return seconds[tool];
}

class HostileFileTest : public ::testing::TestWithParam<Hostile> {};

TEST_P(HostileFileTest, ExitsWithCodeTwoWithinASecondNamingTheFile) {
  ft::test_support::TempDir tmp(std::string("hostile_") + GetParam().id);
  std::string args;
  const fs::path file = GetParam().make(tmp.path(), &args);
  const LimitedRun r = RunLimited(GetParam().tool, args);
  EXPECT_EQ(r.code, 2) << r.output;
  // within a second of the tool's own start
  const double startup = StartupSeconds(GetParam().tool);
  EXPECT_LT(r.seconds - startup, 1.0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(file.string()));
  EXPECT_THAT(r.output, HasSubstr(GetParam().message));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "d" / "train" / "00000"));
  EXPECT_FALSE(fs::exists(tmp.path() / "out.json"));
  std::printf("%-32s exit %d after %.3f s (the tool's start: %.3f s)\n", GetParam().id, r.code,
              r.seconds, startup);
}

INSTANTIATE_TEST_SUITE_P(Cases, HostileFileTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Hostile>& info) {
                           return std::string(info.param.id);
                         });

}  // namespace
