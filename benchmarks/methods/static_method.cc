#include "benchmarks/methods/static_method.h"

namespace ft::benchmarks {

std::vector<float> StaticMethod::DoPredict(const ForecastInput& input) {
  // K * T copies of the query grid
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(input.OutputFloats()));
  for (int k = 0; k < input.samples * input.frames; ++k) {
    out.insert(out.end(), input.query.begin(), input.query.end());
  }
  return out;
}

MethodFactory StaticEntry() {
  MethodFactory f;
  f.role = MethodRole::kBaseline;
  f.rank = 0;
  f.in_default = true;
  f.resolve = [](const std::string&, const MethodContext&) {
    ResolvedMethod m = NamedMethod("static");
    m.make = [] { return std::make_unique<StaticMethod>(); };
    return m;
  };
  return f;
}

}  // namespace ft::benchmarks
