#pragma once
// One writer per output part: the lock every tool takes before it writes into a folder (a
// dataset root, a benchmark's --out, a training --out), so that a second process started on the
// same part refuses at once instead of interleaving its files with the first one's.
//
//   DIR/.lock                 the whole folder: held exclusively by a writer of all of it
//                             (generate-dataset without --shard, merge, run-benchmark
//                             without --shard; train-forecaster locks each stage's state
//                             folder as a whole), shared by every shard writer
//   DIR/.lock.shard-I-of-N    shard I of N: held exclusively by its writer (--shard I/N)
//
// Locks are open file description locks (fcntl F_OFD_SETLK), which the kernel releases when the
// process ends in any way, SIGKILL included; on NFS the client forwards them to the server
// (NFSv4 locks, NLM through lockd for NFSv3). Shards of one count N run side by side; a shard
// writer refuses while the whole folder is written or while a writer of another count is at
// work (their scenes overlap). A writer records "<program>, pid P on host H, <part>, since T"
// in its lock file, and a refused writer names that holder. A released lock's file is removed
// (a writer that opened it in the meantime sees it gone and takes a new one), so a folder
// written to the end holds no lock file; one a killed writer left is simply taken over.
// docs/reliability.md says what the lock guarantees where.
#include <filesystem>
#include <string>

#include "core/shard.h"

namespace ft {

// DIR/.lock and DIR/.lock.shard-I-of-N, and whether a file name is a shard's lock.
std::filesystem::path WholeFolderLockPath(const std::filesystem::path& dir);
std::filesystem::path ShardLockPath(const std::filesystem::path& dir, const Shard& shard);
bool IsShardLockName(const std::string& name);

class WriterLock {
 public:
  // Creates `dir` if missing and takes the lock of the part `shard` names (the whole folder
  // when shard.count == 1). Throws ft::IoError naming the folder and the holder when another
  // process holds the part (or the whole folder, or a shard of another count), and naming the
  // file system's reason when it cannot lock files at all. With the environment variable
  // FT_WRITER_LOCK=off no lock is taken (for file systems without working locks; a warning
  // says so). `flag` names the folder's flag in the error when it cannot be made ("" for none).
  explicit WriterLock(const std::filesystem::path& dir, const Shard& shard = {},
                      const std::string& flag = "--out");
  // Releases the lock and removes its files; removes `dir` (and the parents the lock made for
  // it) again when this lock made it and nothing else was written into it, so a run that fails
  // after the lock leaves no empty folder.
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

 private:
  void LockShard();
  void LockWholeFolder();
  void Release();

  std::filesystem::path dir_;
  Shard shard_;
  std::filesystem::path made_from_;  // the highest folder of dir_ the lock made, if any
  int whole_fd_ = -1;  // DIR/.lock: exclusive (whole folder) or shared (a shard writer)
  int shard_fd_ = -1;  // DIR/.lock.shard-I-of-N
};

}  // namespace ft
