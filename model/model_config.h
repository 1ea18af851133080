#pragma once
// The track model's configuration: a plain struct with in-class defaults and one place that
// (de)serialises it (config.json of a checkpoint). Sizes are chosen for a 2-core CPU (see
// docs/forecaster.md for the cost model); every field can be changed at training time.
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/query_grid.h"

namespace ft::model {

// What the denoising network generates (docs/forecaster.md).
//   kLatentFlow: latent flow matching in the trajectory VAE's latent space (the paper's method;
//                named "forecaster" in files and on the command line);
//   kRawFlow:    flow matching on patchified raw displacements, no VAE (the "w/o VAE" ablation);
//   kRegression: the same network, deterministic, trained with MSE to the one observed future
//                (it predicts the conditional mean; every sample is the same).
enum class Variant { kLatentFlow, kRawFlow, kRegression };
// "forecaster", "raw-flow", "regression": the names in checkpoints, recipes and folder names.
const char* VariantName(Variant v);
// Parses "forecaster" / "raw-flow" / "regression"; ft::InputError listing them otherwise.
Variant VariantFromName(const std::string& name);

// One factorised spatio-temporal transformer: `blocks` blocks alternating spatial and
// temporal self-attention (spatial first), each with gated cross-attention to image tokens
// and an MLP.
struct TransformerConfig {
  int width = 64;  // model dimension
  int heads = 4;   // attention heads (width % heads == 0)
  int blocks = 4;  // number of blocks (spatial, temporal, spatial, ...)
  int mlp_ratio = 4;
};

// The values ModelConfig::frame_input takes, the default first.
const std::vector<std::string>& FrameInputs();

struct ModelConfig {
  Variant variant = Variant::kLatentFlow;

  // the data the model is made for (a checkpoint only accepts exactly these)
  int frames = 24;       // T, frames per future, frame 0 included
  int grid = 32;         // Gy = Gx, query grid points per side
  int resolution = 256;  // input frame width = height in pixels
  // the query grid of these (core/query_grid.h): point i at pixel (i + 0.5) * resolution / grid
  QueryGrid Grid() const { return SquareQueryGrid(resolution, grid); }

  // image encoder: the frame is area-downsampled to image_size and a CNN trained from
  // scratch maps it to image_tokens x image_tokens tokens
  int image_size = 128;
  int image_tokens = 8;
  int cnn_width = 32;  // channels of the first CNN stage (doubled per stride-2 stage, up to 4x)
  // optional user TorchScript encoder (file in the checkpoint folder; empty: the CNN). It maps
  // float [B, 3, image_size, image_size] in [-1, 1] to [B, C, h, w]; it is frozen and a
  // linear layer projects C to the model width.
  std::string torchscript_encoder;
  int torchscript_channels = 0;
  int torchscript_tokens = 0;  // h = w of its output
  // conditioning frames: 1 (frame 0) or 2 (frames 0 and 1); frame-index embeddings are added
  // to the image tokens of the denoiser (the VAE sees frame 0 only, as in the paper)
  int cond_frames = 1;
  // how the denoiser's image encoder takes two frames: "tokens" (each frame through the CNN
  // on its own, one set of tokens per frame, told apart by the frame-index embeddings), or
  // "difference" (one 6-channel image, frame 0 and frame 1 minus frame 0, through the CNN:
  // one set of tokens whose every cell sees the motion inside it); written to config.json
  // only when not "tokens"; "difference" needs cond_frames 2 and the CNN
  std::string frame_input = "tokens";  // one of FrameInputs()
  // motion mask (model/motion_mask.h): channels of its pixel-aligned CNN; 0 = none (every
  // point's displacement is generated as is; the default of a config that omits the field)
  int motion_mask_width = 0;

  // trajectory representation
  int patch = 8;              // r: spatial patch of the trajectory grid (grid % patch == 0)
  int latent_channels = 8;    // D of the VAE latent
  int fourier_features = 16;  // learnable Fourier features per point (even)
  // VAE decoder output (model/trajectory_vae.h): 0 = a linear map of each latent cell's token
  // to its r x r points' displacements (the default of a config that omits the field);
  // > 0 = the point decoder, with pixel-aligned image features of this many channels: each
  // point attends over its sample's cells and takes an affine motion of its frame-0 position
  int point_decoder_width = 0;
  TransformerConfig vae_encoder{64, 4, 2, 4};
  TransformerConfig vae_decoder{64, 4, 4, 4};
  TransformerConfig denoiser{64, 4, 4, 4};

  // sampling
  int sampling_steps = 10;  // integration steps from t = 0 (noise) to t = 1 (data)
  // the integrator: "euler" (one velocity per step), or "heun" (Heun's second-order method: a
  // second velocity at the step's end, averaged with the first, on every step but the last,
  // so 2 steps - 1 network evaluations); written to config.json only when not "euler"
  std::string sampler = "euler";
  // the standard deviation of the noise the integration starts from (a temperature: above 1
  // the samples spread further than the learnt distribution, below 1 less); written to
  // config.json only when not 1
  double noise_scale = 1.0;
  int sample_chunk = 64;  // samples per forward pass (bounds memory)
  // motion mask: a point moves in the samples when its predicted probability of moving
  // exceeds this (0.5: the most likely label; lower keeps more of the objects' edge points
  // moving with them, at the price of floor points near the objects)
  double motion_gate_threshold = 0.5;

  // statistics measured on the training split (set by training, stored in the checkpoint)
  double displacement_scale = 0.05;  // std of normalised displacements x_t - x_0
  std::vector<double> latent_mean;   // per latent channel (latent flow only)
  std::vector<double> latent_std;

  int LatentGrid() const { return grid / patch; }
  int Tokens() const { return frames * LatentGrid() * LatentGrid(); }
  // channels per generated token: latent D (latent flow) or r*r*2 raw displacements
  int TokenChannels() const;
};

// Checks every field; throws ft::InputError naming the field ("<where>: patch: ...").
void Validate(const ModelConfig& config, const std::string& where);

OrderedJson ToJson(const ModelConfig& config);
// Strict: unknown keys are an error. `where` names the source in messages.
ModelConfig ModelConfigFromJson(const Json& json, const std::string& where);

}  // namespace ft::model
