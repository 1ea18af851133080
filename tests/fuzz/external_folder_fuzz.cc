// The checks of a folder of external predictions or tracks (benchmarks/external/external_files.h):
// the bytes are the .npy a user put at <dir>/eval-id/00000/<file>; the first byte picks which file
// (tracks: float32 [2, 16, 4, 4, 2] finite; visible: uint8 [2, 16, 4, 4] of 0 or 1).
#include "benchmarks/external/external_files.h"
#include "tests/fuzz/fuzz_target.h"

FT_FUZZ_TARGET(external_folder) {
  if (size < 1) return;
  const bool tracks = data[0] % 2 == 0;
  const std::string file = tracks ? "tracks.npy" : "visible.npy";
  const auto path = ft::fuzz::WriteScratchFile("predictions/eval-id/00000/" + file,
                                               ft::fuzz::AsText(data + 1, size - 1));
  const ft::benchmarks::ExternalFolder folder{ft::fuzz::ScratchDir() / "predictions",
                                              "predictions folder",
                                              "<dir>/<split>/<scene>/tracks.npy files"};
  ft::fuzz::ExpectRefusal([&] {
    if (tracks) {
      ft::benchmarks::ReadExternalArray(folder, path, "'" + path.string() + "'",
                                        ft::DType::kFloat32, {2, 16, 4, 4, 2},
                                        "expected float32 [2, 16, 4, 4, 2]");
    } else {
      ft::benchmarks::ReadExternalArray(folder, path, "'" + path.string() + "'", ft::DType::kUInt8,
                                        {2, 16, 4, 4}, "expected uint8 [2, 16, 4, 4]",
                                        /*binary=*/true);
    }
  });
}
