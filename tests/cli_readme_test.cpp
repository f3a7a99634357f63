// The README's command-line synopsis against the executable's own help: every command `vigil
// --help` lists has a line in the synopsis, and every --option a synopsis line names is one that
// `vigil COMMAND --help` accepts (issue 10 §2: the CLI section cannot drift from --help).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace {

std::string readme_synopsis() {
  const std::string readme = vigil::test::read_text(std::filesystem::path(VIGIL_TEST_DATA) / ".." / ".." / "README.md");
  const auto section = readme.find("## Command line");
  const auto open = readme.find("```\n", section);
  const auto close = readme.find("```", open + 4);
  if (section == std::string::npos || open == std::string::npos || close == std::string::npos) return "";
  return readme.substr(open + 4, close - open - 4);
}

TEST(CliReadme, SynopsisNamesEveryCommandAndOnlyRealOptions) {
  VIGIL_REQUIRE_EXE();
  const std::string synopsis = readme_synopsis();
  ASSERT_FALSE(synopsis.empty()) << "README.md: no code block under '## Command line'";

  // The commands of `vigil --help`: lines "  NAME   description".
  const auto top = vigil::test::run_vigil("--help");
  ASSERT_EQ(top.exit_code, 0);
  std::set<std::string> commands;
  {
    std::istringstream in(top.output);
    std::string line;
    const std::regex entry(R"(^  ([a-z]+) +\S)");
    std::smatch m;
    while (std::getline(in, line))
      if (std::regex_search(line, m, entry)) commands.insert(m[1]);
  }
  ASSERT_GT(commands.size(), 10u);

  std::set<std::string> documented;
  std::istringstream in(synopsis);
  std::string line;
  int options_checked = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(R"(^vigil ([a-z]+)( (info|filter|generate|record|trend))?)"))) continue;
    const std::string command = m[1], sub = m[3];
    documented.insert(command);
    const std::string usage = line.substr(0, line.find('#'));  // the comment may name other commands' flags
    const auto help = vigil::test::run_vigil(command + (sub.empty() ? "" : " " + sub) + " --help");
    ASSERT_EQ(help.exit_code, 0) << line;
    const std::regex option(R"(--([a-z][a-z-]*))");
    for (auto it = std::sregex_iterator(usage.begin(), usage.end(), option); it != std::sregex_iterator(); ++it) {
      const std::string name = (*it)[1];
      EXPECT_NE(help.output.find("--" + name), std::string::npos)
          << "README synopsis: `vigil " << command << (sub.empty() ? "" : " " + sub) << "` has no option --" << name;
      ++options_checked;
    }
  }
  for (const auto& c : commands) EXPECT_TRUE(documented.count(c)) << "README synopsis lacks `vigil " << c << "`";
  EXPECT_GT(options_checked, 30);
}

}  // namespace
