#pragma once
// A share of a job split over N processes (`--shard i/N`, e.g. one task of a SLURM job
// array): item g belongs to shard g % N. Used by generate-dataset (scenes) and run-benchmark
// (predictions).
#include <string>

namespace ft {

struct Shard {
  int index = 0;  // i, 0 <= i < count
  int count = 1;  // N >= 1

  bool Owns(long long item) const { return item % count == index; }
};

// Parses "i/N" with 0 <= i < N; throws ft::InputError naming `flag` otherwise.
Shard ParseShard(const std::string& text, const std::string& flag = "--shard");

}  // namespace ft
