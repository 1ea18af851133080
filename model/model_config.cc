#include "model/model_config.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/json_reader.h"

namespace ft::model {
namespace {

double GridOffset(const ModelConfig& c) { return c.Grid().X(0); }
double GridStride(const ModelConfig& c) { return static_cast<double>(c.Grid().CellX()); }

[[noreturn]] void Bad(const std::string& where, const char* field, const std::string& what) {
  throw InputError(where + ": " + field + ": " + what);
}

// Refuses `value` unless it is one of `allowed`, naming them all (must be "a" or "b").
void RequireOneOf(const std::string& where, const char* field, const std::string& value,
                  const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string expected;
  for (const std::string& v : allowed) expected += (expected.empty() ? "\"" : " or \"") + v + "\"";
  Bad(where, field, "must be " + expected);
}

void ValidateTransformer(const TransformerConfig& t, const std::string& where, const char* name) {
  if (t.width < 8 || t.width > 4096) Bad(where, name, "width must be in [8, 4096]");
  if (t.heads < 1 || t.width % t.heads != 0) Bad(where, name, "heads must divide width");
  if (t.blocks < 1 || t.blocks > 64) Bad(where, name, "blocks must be in [1, 64]");
  if (t.mlp_ratio < 1 || t.mlp_ratio > 16) Bad(where, name, "mlp_ratio must be in [1, 16]");
}

// The JSON keys of the config structs (core/json_reader.h: FieldsToJson, ReadFields).
const auto kTransformerFields = [](auto& t, auto&& f) {
  f("width", t.width);
  f("heads", t.heads);
  f("blocks", t.blocks);
  f("mlp_ratio", t.mlp_ratio);
};
// ModelConfig's plain fields (variant, transformers and statistics are handled apart): the
// data's, then, after the query grid's offset and stride (derived from them, written for the
// reader of the file), the network's
const auto kDataFields = [](auto& c, auto&& f) {
  f("frames", c.frames);
  f("grid", c.grid);
  f("resolution", c.resolution);
};
const auto kModelFields = [](auto& c, auto&& f) {
  f("image_size", c.image_size);
  f("image_tokens", c.image_tokens);
  f("cnn_width", c.cnn_width);
  f("torchscript_encoder", c.torchscript_encoder);
  f("torchscript_channels", c.torchscript_channels);
  f("torchscript_tokens", c.torchscript_tokens);
  f("cond_frames", c.cond_frames);
  f("motion_mask_width", c.motion_mask_width);
  f("patch", c.patch);
  f("latent_channels", c.latent_channels);
  f("fourier_features", c.fourier_features);
  f("point_decoder_width", c.point_decoder_width);
  f("sampling_steps", c.sampling_steps);
  f("sample_chunk", c.sample_chunk);
  f("motion_gate_threshold", c.motion_gate_threshold);
  f("displacement_scale", c.displacement_scale);
};
constexpr const char* kTransformers[] = {"vae_encoder", "vae_decoder", "denoiser"};

template <class Config>  // ModelConfig or const ModelConfig
auto& TransformerOf(Config& c, int i) {
  return i == 0 ? c.vae_encoder : i == 1 ? c.vae_decoder : c.denoiser;
}

std::vector<double> ReadDoubles(JsonObjectReader& r, const char* key) {
  std::vector<double> out;
  if (!r.Has(key)) return out;
  const Json& a = r.Array(key);
  for (const Json& v : a) {
    if (!v.is_number()) Bad(r.where(), key, "expected an array of numbers");
    out.push_back(v.get<double>());
  }
  return out;
}

}  // namespace

namespace {

// Every variant with its name in files and on the command line, in the order of the messages.
constexpr std::pair<Variant, const char*> kVariantNames[] = {
    {Variant::kLatentFlow, "forecaster"},
    {Variant::kRawFlow, "raw-flow"},
    {Variant::kRegression, "regression"},
};

}  // namespace

const std::vector<std::string>& FrameInputs() {
  static const std::vector<std::string> values = {"tokens", "difference"};
  return values;
}

const char* VariantName(Variant v) {
  for (const auto& [variant, name] : kVariantNames)
    if (variant == v) return name;
  return "?";
}

Variant VariantFromName(const std::string& name) {
  std::string valid;
  for (const auto& [variant, n] : kVariantNames) {
    if (name == n) return variant;
    valid += (valid.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown forecaster variant '" + name + "' (valid: " + valid + ")");
}

int ModelConfig::TokenChannels() const {
  return variant == Variant::kLatentFlow ? latent_channels : patch * patch * 2;
}

void Validate(const ModelConfig& c, const std::string& where) {
  if (c.frames < 2 || c.frames > 512) Bad(where, "frames", "must be in [2, 512]");
  if (c.grid < 1 || c.grid > 512) Bad(where, "grid", "must be in [1, 512]");
  if (c.resolution < 8 || c.resolution > 4096) Bad(where, "resolution", "must be in [8, 4096]");
  if (!c.Grid().Divides())
    Bad(where, "grid",
        "must divide the resolution (each query point sits at the centre of a "
        "whole cell)");
  if (c.image_size < 8 || c.resolution % c.image_size != 0)
    Bad(where, "image_size", "must divide the resolution (" + std::to_string(c.resolution) + ")");
  if (c.torchscript_encoder.empty()) {
    int side = c.image_size / 4;
    while (side > c.image_tokens && side % 2 == 0) side /= 2;
    if (c.image_size % 4 != 0 || side != c.image_tokens)
      Bad(where, "image_tokens", "must be image_size / 4 / 2^k for the CNN");
  } else if (c.torchscript_channels < 1 || c.torchscript_tokens < 1) {
    Bad(where, "torchscript_channels", "a TorchScript encoder needs its channels and tokens");
  }
  if (c.cnn_width < 4 || c.cnn_width > 1024) Bad(where, "cnn_width", "must be in [4, 1024]");
  if (c.cond_frames != 1 && c.cond_frames != 2) Bad(where, "cond_frames", "must be 1 or 2");
  RequireOneOf(where, "frame_input", c.frame_input, FrameInputs());
  if (c.frame_input == "difference" && (c.cond_frames != 2 || !c.torchscript_encoder.empty()))
    Bad(where, "frame_input",
        "\"difference\" needs cond_frames 2 and the CNN (no TorchScript encoder)");
  if (c.motion_mask_width != 0 && (c.motion_mask_width < 2 || c.motion_mask_width > 512))
    Bad(where, "motion_mask_width", "must be 0 (no motion mask) or in [2, 512]");
  if (c.point_decoder_width != 0 && (c.point_decoder_width < 2 || c.point_decoder_width > 512))
    Bad(where, "point_decoder_width", "must be 0 (linear patch decoder) or in [2, 512]");
  if (c.patch < 1 || c.grid % c.patch != 0) Bad(where, "patch", "must divide the grid");
  if (c.latent_channels < 1 || c.latent_channels > 256)
    Bad(where, "latent_channels", "must be in [1, 256]");
  if (c.fourier_features < 2 || c.fourier_features % 2 != 0)
    Bad(where, "fourier_features", "must be even and >= 2");
  ValidateTransformer(c.vae_encoder, where, "vae_encoder");
  ValidateTransformer(c.vae_decoder, where, "vae_decoder");
  ValidateTransformer(c.denoiser, where, "denoiser");
  if (!(c.motion_gate_threshold > 0.0 && c.motion_gate_threshold < 1.0))
    Bad(where, "motion_gate_threshold", "must be a probability in (0, 1)");
  RequireOneOf(where, "sampler", c.sampler, {"euler", "heun"});
  if (!(c.noise_scale > 0.0 && c.noise_scale <= 10.0))
    Bad(where, "noise_scale", "must be in (0, 10]");
  if (c.sampling_steps < 1 || c.sampling_steps > 1000)
    Bad(where, "sampling_steps", "must be in [1, 1000]");
  if (c.sample_chunk < 1) Bad(where, "sample_chunk", "must be >= 1");
  if (!(c.displacement_scale > 0)) Bad(where, "displacement_scale", "must be positive");
  const std::size_t d = static_cast<std::size_t>(c.latent_channels);
  if (!c.latent_mean.empty() && c.latent_mean.size() != d)
    Bad(where, "latent_mean", "needs latent_channels values");
  if (c.latent_std.size() != c.latent_mean.size())
    Bad(where, "latent_std", "needs as many values as latent_mean");
  for (double s : c.latent_std)
    if (!(s > 0)) Bad(where, "latent_std", "values must be positive");
}

OrderedJson ToJson(const ModelConfig& c) {
  OrderedJson j;
  j["variant"] = VariantName(c.variant);
  FieldsToJson(c, kDataFields, &j);
  j["grid_offset"] = GridOffset(c);
  j["grid_stride"] = GridStride(c);
  FieldsToJson(c, kModelFields, &j);
  if (c.frame_input != ModelConfig().frame_input) j["frame_input"] = c.frame_input;
  if (c.sampler != ModelConfig().sampler) j["sampler"] = c.sampler;
  if (c.noise_scale != ModelConfig().noise_scale) j["noise_scale"] = c.noise_scale;
  for (int i = 0; i < 3; ++i)
    j[kTransformers[i]] = FieldsToJson(TransformerOf(c, i), kTransformerFields);
  j["latent_mean"] = c.latent_mean;
  j["latent_std"] = c.latent_std;
  return j;
}

ModelConfig ModelConfigFromJson(const Json& json, const std::string& where) {
  if (!json.is_object()) throw InputError(where + ": expected a JSON object");
  ModelConfig c;
  JsonObjectReader r(json, where);
  std::string variant = VariantName(c.variant);
  r.Read("variant", &variant);
  c.variant = VariantFromName(variant);
  ReadFields(r, &c, kDataFields);
  ReadFields(r, &c, kModelFields);
  r.Read("frame_input", &c.frame_input);
  r.Read("sampler", &c.sampler);
  r.Read("noise_scale", &c.noise_scale);
  // the query grid's offset and stride, optional, must be the ones the data fields give
  std::optional<double> offset, stride;
  if (r.Has("grid_offset")) r.Read("grid_offset", &offset.emplace());
  if (r.Has("grid_stride")) r.Read("grid_stride", &stride.emplace());
  for (int i = 0; i < 3; ++i) {
    if (!r.Has(kTransformers[i])) continue;
    JsonObjectReader t = r.Child(kTransformers[i]);
    ReadFields(t, &TransformerOf(c, i), kTransformerFields);
    t.Finish();
  }
  c.latent_mean = ReadDoubles(r, "latent_mean");
  c.latent_std = ReadDoubles(r, "latent_std");
  r.Finish();
  Validate(c, where);
  if (offset && *offset != GridOffset(c))
    Bad(where, "grid_offset",
        "must be half a grid cell, " + std::to_string(GridOffset(c)) + " px (the query grid)");
  if (stride && *stride != GridStride(c))
    Bad(where, "grid_stride",
        "must be resolution / grid, " + std::to_string(GridStride(c)) + " px (the query grid)");
  return c;
}

}  // namespace ft::model
