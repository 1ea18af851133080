#include "generator/npz_writer.h"

#include <zip.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ft::generator {
namespace fs = std::filesystem;

NpzWriter::NpzWriter(fs::path path) : path_(std::move(path)), temp_(TemporarySibling(path_)) {
  zip_ = zipOpen64(temp_.c_str(), APPEND_STATUS_CREATE);
  if (zip_ == nullptr) throw IoError("cannot create '" + temp_.string() + "'");
}

NpzWriter::~NpzWriter() {
  if (finished_) return;
  if (zip_ != nullptr) zipClose(static_cast<zipFile>(zip_), nullptr);
  std::error_code ec;
  fs::remove(temp_, ec);
}

void NpzWriter::AddMember(const std::string& name, const std::string& bytes) {
  zipFile zf = static_cast<zipFile>(zip_);
  zip_fileinfo info{};  // all-zero timestamps: 1980-01-00 for every member
  const bool zip64 = bytes.size() >= 0xffffffffu;
  if (zipOpenNewFileInZip64(zf, name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                            Z_BEST_SPEED, zip64 ? 1 : 0) != ZIP_OK) {
    throw IoError("'" + temp_.string() + "': cannot add " + name);
  }
  // in chunks: zipWriteInFileInZip takes an unsigned length
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const unsigned n = static_cast<unsigned>(std::min(kChunk, bytes.size() - at));
    if (zipWriteInFileInZip(zf, bytes.data() + at, n) != ZIP_OK) {
      throw IoError("'" + temp_.string() + "': cannot write " + name);
    }
  }
  if (zipCloseFileInZip(zf) != ZIP_OK) {
    throw IoError("'" + temp_.string() + "': cannot finish " + name);
  }
}

void NpzWriter::Add(const std::string& key, DType dtype, const std::vector<std::int64_t>& shape,
                    const void* data) {
  AddMember(key + ".npy", EncodeNpy(dtype, shape, data));
}

void NpzWriter::AddBool(const std::string& key, const std::vector<std::int64_t>& shape,
                        const std::vector<std::uint8_t>& data) {
  // a uint8 .npy whose descr says bool: the same header length and payload
  std::string bytes = EncodeNpy(DType::kUInt8, shape, data.data());
  const std::size_t descr = bytes.find("'|u1'");
  FT_CHECK(descr != std::string::npos && descr < 128);
  bytes.replace(descr, 5, "'|b1'");
  AddMember(key + ".npy", bytes);
}

void NpzWriter::Finish() {
  const int rc = zipClose(static_cast<zipFile>(zip_), nullptr);
  zip_ = nullptr;
  if (rc != ZIP_OK) throw IoError("cannot close '" + temp_.string() + "'");
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) {
    throw IoError("cannot rename '" + temp_.string() + "' to '" + path_.string() +
                  "': " + ec.message());
  }
  finished_ = true;
}

}  // namespace ft::generator
