#include "dataset/data_identity.h"

#include "core/error.h"

namespace ft::dataset {

DataIdentity DataIdentity::OfSplit(const Manifest& manifest, const std::string& split) {
  const SplitEntry& e = manifest.Split(split);
  DataIdentity id;
  id.generator_version = manifest.generator_version();
  id.preset = e.preset;
  id.engine = e.engine;
  id.resolution = e.width;
  id.grid = e.grid;
  id.frames = e.frames;
  return id;
}

Json ReadCheckpointConfig(const std::filesystem::path& checkpoint_dir) {
  const std::filesystem::path path = CheckpointConfigFile(checkpoint_dir);
  if (!std::filesystem::is_regular_file(path))
    throw InputError("'" + checkpoint_dir.string() +
                     "': no config.json (not a forecaster checkpoint folder)");
  Json j = ReadJsonFile(path);
  const std::string where = "'" + path.string() + "'";
  const auto format = j.is_object() ? j.find("format") : j.end();
  if (format == j.end() || *format != kCheckpointFormat)
    throw InputError(where + ": not a '" + kCheckpointFormat + "' file (its \"format\")");
  const auto version = j.find("format_version");
  if (version == j.end() || *version != kCheckpointFormatVersion)
    throw InputError(where + ": unsupported format_version (this build reads " +
                     std::to_string(kCheckpointFormatVersion) + ")");
  return j;
}

DataIdentity DataIdentity::OfCheckpoint(const std::filesystem::path& checkpoint_dir) {
  const Json j = ReadCheckpointConfig(checkpoint_dir);
  return FromTrainingRecord(j.contains("training") ? j["training"] : Json::object(),
                            "'" + CheckpointConfigFile(checkpoint_dir).string() + "'");
}

DataIdentity DataIdentity::FromTrainingRecord(const Json& training, const std::string& where) {
  DataIdentity id;
  const Json* generator = nullptr;
  if (training.is_object() && training.contains("data") && training["data"].is_object() &&
      training["data"].contains("generator")) {
    generator = &training["data"]["generator"];
  }
  try {
    if (generator != nullptr) {
      id.generator_version = generator->at("version").get<std::string>();
      id.preset = generator->at("preset").get<std::string>();
      id.engine = generator->at("engine").get<std::string>();
      id.resolution = generator->at("resolution").get<int>();
      id.grid = generator->at("grid").get<int>();
      id.frames = generator->at("frames").get<int>();
      return id;
    }
    id.generator_version = training.at("version").get<std::string>();
    id.recorded = false;
    return id;
  } catch (const Json::exception&) {
    throw InputError(where +
                     ": training.data.generator must hold version, preset, engine, "
                     "resolution, grid and frames (or the record a training.version)");
  }
}

OrderedJson DataIdentity::ToJson() const {
  return {{"version", generator_version}, {"preset", preset}, {"engine", engine},
          {"resolution", resolution},     {"grid", grid},     {"frames", frames}};
}

std::string JoinDifferences(const std::vector<std::string>& differences) {
  std::string s;
  for (const std::string& d : differences) s += (s.empty() ? "" : "; ") + d;
  return s;
}

std::vector<std::string> TrainingDataDifferences(const DataIdentity& trained,
                                                 const DataIdentity& evaluated) {
  std::vector<std::string> out;
  if (trained.generator_version != evaluated.generator_version) {
    out.push_back("generator " + trained.generator_version + ", evaluated on " +
                  evaluated.generator_version);
  }
  if (!trained.recorded) return out;
  if (trained.engine != evaluated.engine) {
    out.push_back("engine " + trained.engine + ", evaluated on " + evaluated.engine);
  }
  const auto number = [&](const char* what, int a, int b) {
    if (a != b) {
      out.push_back(std::string(what) + " " + std::to_string(a) + ", evaluated on " +
                    std::to_string(b));
    }
  };
  number("resolution", trained.resolution, evaluated.resolution);
  number("grid", trained.grid, evaluated.grid);
  number("frames", trained.frames, evaluated.frames);
  return out;
}

}  // namespace ft::dataset
