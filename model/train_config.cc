#include "model/train_config.h"

#include "core/error.h"
#include "core/json_reader.h"
#include "model/train_stages.h"

namespace ft::model {

namespace {

// The JSON keys of a stage's settings and of the recipe's plain fields (core/json_reader.h).
const auto kStageFields = [](auto& s, auto&& f) {
  f("steps", s.steps);
  f("batch_size", s.batch_size);
  f("lr", s.lr);
  f("warmup_steps", s.warmup_steps);
  f("lr_final_fraction", s.lr_final_fraction);
};
// Settings written only when they differ from their default ("off"), so that the records and
// resumable states of recipes without them read as before.
const auto kStageOptionalFields = [](auto& s, auto&& f) {
  f("ema_decay", s.ema_decay);
  f("flip", s.flip);
};

OrderedJson StageToJson(const StageConfig& s) {
  OrderedJson j = FieldsToJson(s, kStageFields);
  const OrderedJson set = FieldsToJson(s, kStageOptionalFields);
  const OrderedJson off = FieldsToJson(StageConfig(), kStageOptionalFields);
  for (const auto& [key, value] : set.items())
    if (value != off.at(key)) j[key] = value;
  return j;
}
const auto kRecipeFields = [](auto& c, auto&& f) {
  f("beta", c.beta);
  f("huber_delta_px", c.huber_delta_px);
  f("weight_decay", c.weight_decay);
  f("clip_grad_norm", c.clip_grad_norm);
  f("stats_scenes", c.stats_scenes);
  f("checkpoint_every", c.checkpoint_every);
  f("log_every", c.log_every);
};

void ValidateStage(const StageConfig& s, const char* name) {
  const std::string w = std::string(name) + ": ";
  if (s.steps < 1) throw InputError(w + "steps must be >= 1");
  if (s.batch_size < 1) throw InputError(w + "batch_size must be >= 1");
  if (!(s.lr > 0)) throw InputError(w + "lr must be positive");
  if (s.warmup_steps < 0) throw InputError(w + "warmup_steps must be >= 0");
  if (!(s.lr_final_fraction >= 0 && s.lr_final_fraction <= 1))
    throw InputError(w + "lr_final_fraction must be in [0, 1]");
  if (!(s.ema_decay >= 0 && s.ema_decay < 1)) throw InputError(w + "ema_decay must be in [0, 1)");
}

}  // namespace

OrderedJson ToJson(const TrainConfig& c) {
  OrderedJson j;
  j["data"] = c.data.string();
  j["split"] = c.split;
  j["out"] = c.out.string();
  j["stages"] = c.stages;
  j["threads"] = c.threads;
  j["seed"] = c.seed;
  j["max_scenes"] = c.max_scenes;
  j["device"] = c.device;
  OrderedJson m = ToJson(c.model);
  for (const char* k : {"variant", "displacement_scale", "latent_mean", "latent_std"}) m.erase(k);
  j["model"] = m;
  for (const TrainStage& s : TrainStages()) j[s.key] = StageToJson(c.*s.settings);
  FieldsToJson(c, kRecipeFields, &j);
  j["resume"] = c.resume;
  j["stop_after_steps"] = c.stop_after_steps;
  j["command"] = c.command;
  return j;
}

void ReadTrainConfigJson(const Json& json, const std::string& where, TrainConfig* c) {
  if (!json.is_object()) throw InputError(where + ": expected a JSON object");
  JsonObjectReader r(json, where);
  if (r.Has("model")) {
    Json m = json["model"];
    m["variant"] = VariantName(Variant::kLatentFlow);
    c->model = ModelConfigFromJson(m, where + ": model");
    r.Child("model");
  }
  for (const TrainStage& s : TrainStages()) {
    if (!r.Has(s.key)) continue;
    JsonObjectReader child = r.Child(s.key);
    ReadFields(child, &(c->*s.settings), kStageFields);
    ReadFields(child, &(c->*s.settings), kStageOptionalFields);
    child.Finish();
  }
  ReadFields(r, c, kRecipeFields);
  r.Finish();
}

void ValidateTrainConfig(const TrainConfig& c) {
  for (const std::string& s : c.stages) FindTrainStage(s);
  if (c.out.empty()) throw InputError("--out is required");
  for (const TrainStage& s : TrainStages()) ValidateStage(c.*s.settings, s.name);
  if (c.checkpoint_every < 1 || c.log_every < 1)
    throw InputError("checkpoint_every and log_every must be >= 1");
  // the losses' and the optimiser's settings; stats_scenes 0 would leave the latent
  // statistics undefined (NaN) after the VAE has trained
  if (!(c.beta >= 0)) throw InputError("beta must be >= 0");
  if (!(c.huber_delta_px > 0)) throw InputError("huber_delta_px must be positive");
  if (!(c.weight_decay >= 0)) throw InputError("weight_decay must be >= 0");
  if (!(c.clip_grad_norm > 0)) throw InputError("clip_grad_norm must be positive");
  if (c.stats_scenes < 1) throw InputError("stats_scenes must be >= 1");
  Validate(c.model, "model");
}

}  // namespace ft::model
