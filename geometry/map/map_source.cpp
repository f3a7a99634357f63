#include "geometry/map/map_source.hpp"

#include <charconv>

#include "common/input_error.hpp"
#include "geometry/map/generate.hpp"

namespace vigil::geometry {

Map resolve_map(const std::string& spec, const std::filesystem::path& maps_dir, LoadReport* report) {
  const std::string prefix = "generated:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string rest = spec.substr(prefix.size());
    const auto colon = rest.find(':');
    if (colon == std::string::npos) throw InputError(spec, 0, "expected generated:KIND:SEED");
    const std::string kind = rest.substr(0, colon), seed_text = rest.substr(colon + 1);
    std::uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), seed);
    if (ec != std::errc() || end != seed_text.data() + seed_text.size())
      throw InputError(spec, 0, "seed '" + seed_text + "' is not a non-negative integer");
    try {
      Map map = generate_map(kind, seed);
      map.source = spec;
      if (report) report->raw_vertices = map_info(map).vertices;
      return map;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(spec, 0, e.what());
    }
  }
  std::filesystem::path path(spec);
  if (!maps_dir.empty() && path.is_relative()) path = maps_dir / path;
  return load_map(path, report);
}

}  // namespace vigil::geometry
