#pragma once
// The leaderboard files of a benchmark run (SPEC section 8):
//   leaderboard.md    a table per split like the paper's Table 3 (FVMD, FVMD(S), Best-of-K,
//                     LRTL), plus mse_min / mse_mean / mse_meant and kappa
//   leaderboard.csv   one row per (split, method): split, method, fvmd, fvmd_s, best_of_k,
//                     mse_min, mse_mean, mse_meant, lrtl, kappa, kappa_gt
//   leaderboard.json  everything, per split and per scene, with config, versions, timings
//   leaderboard.html  self-contained: the tables, metric charts (inline SVG) and sampled
//                     trajectories over frame 0 per method and scene (inline PNG + SVG,
//                     blue -> purple -> pink with time)
// Privileged rows (oracles) are marked; the oracle on the data's own engine is the floor.
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/benchmark_runner.h"
#include "core/json_io.h"

namespace ft::benchmarks {

// The four files' paths in `out`, in the order above.
std::vector<std::filesystem::path> LeaderboardFiles(const std::filesystem::path& out);

// The CSV header, exactly.
inline constexpr const char* kLeaderboardCsvHeader =
    "split,method,fvmd,fvmd_s,best_of_k,mse_min,mse_mean,mse_meant,lrtl,kappa,kappa_gt";

std::string LeaderboardMarkdown(const BenchmarkResult& result);
std::string LeaderboardCsv(const BenchmarkResult& result);
OrderedJson LeaderboardJson(const BenchmarkResult& result);
std::string LeaderboardHtml(const BenchmarkResult& result);

// A metric value as the tables print it: 3-4 significant digits, "n/a" for NaN.
std::string FormatMetric(double value);

// Standard base64 (RFC 4648, with padding), for inline images.
std::string Base64(const std::string& bytes);

// Writes the four files into `out`: each is first written completely under a temporary
// name, then all are renamed into place, so no file is ever half-written and a failure
// before the renames leaves none. Throws ft::IoError.
void WriteLeaderboard(const BenchmarkResult& result, const std::filesystem::path& out);

}  // namespace ft::benchmarks
