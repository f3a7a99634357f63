#include "experiments/tables/records.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "common/input_error.hpp"
#include "common/range_json.hpp"

namespace vigil::experiments::tables {

namespace {

using nlohmann::json;

// nlohmann's message without its "[json.exception.out_of_range.406] " tag.
std::string without_tag(const std::string& what) {
  const auto end = what.find("] ");
  return what.rfind("[json.exception", 0) == 0 && end != std::string::npos ? what.substr(end + 2) : what;
}

}  // namespace

std::vector<JobRecord> load_runs(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot open (is this a sweep output directory?)");
  std::vector<JobRecord> records;
  std::map<std::string, int> first_line;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    // getline stops at end of file without a newline only on the last, unterminated line: what
    // a writer killed mid-line leaves behind.
    const bool unterminated = in.eof();
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      throw InputError(file.string(), line,
                       std::string(unterminated ? "torn last line (a sweep killed mid-write?): " : "invalid JSON: ") + e.what());
    } catch (const json::exception& e) {  // out_of_range.406: a number such as 1e400
      throw InputError(file.string(), line, "invalid JSON (numbers must fit a double): " + without_tag(e.what()));
    }
    JobRecord record;
    try {
      record = job_record_from_json(j, file.string(), line);
    } catch (const json::exception& e) {  // a field of the wrong JSON type that no check above named
      throw InputError(file.string(), line, "malformed job record: " + without_tag(e.what()));
    }
    const auto [it, inserted] = first_line.emplace(record.job, line);
    if (!inserted)
      throw InputError(file.string(), line, "duplicate job id \"" + record.job + "\" (first on line " + std::to_string(it->second) + ")");
    records.push_back(std::move(record));
  }
  if (records.empty()) throw InputError(file.string(), 0, "no job records");
  std::sort(records.begin(), records.end(), [](const JobRecord& a, const JobRecord& b) { return a.job < b.job; });
  return records;
}

bool is_cpp_reference(const JobRecord& r) {
  if (r.planner != "cpp") return false;
  const auto it = r.params.find("reduce");
  return it == r.params.end() || (it->is_boolean() && !it->get<bool>());
}

std::string cpp_partition(const JobRecord& r) {
  const auto it = r.params.find("partition");
  return it != r.params.end() && it->is_string() ? it->get<std::string>() : "not recorded";
}

std::optional<int> rds_samples(const JobRecord& r) {
  if (r.planner != "rds") return std::nullopt;
  const auto reduce = r.params.find("reduce");
  if (reduce != r.params.end() && reduce->is_boolean() && reduce->get<bool>()) return std::nullopt;
  const auto m = r.params.find("samples");
  if (m == r.params.end() || !m->is_number_integer()) return std::nullopt;
  return m->get<int>();
}

}  // namespace vigil::experiments::tables
