// The reference pages stay true to the code: docs/descriptor.md is the output of `sgfpt schema`
// (tune::schema_reference: io::descriptor_reference, generated from the resolved descriptor and
// the registered kinds' schemas, then the tune descriptor's tune::tune_reference) and describes
// every key the parsers accept; docs/cli.md names every subcommand and
// option `sgfpt --help` lists; no page links a file that is not in the repository.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "descriptor_cases.hpp"
#include <sgfpt/fuzzy/membership.hpp>
#include <sgfpt/integrator_registry.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_doc.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/registry.hpp>
#include <sgfpt/sigmoid/sigmoid_registry.hpp>
#include <sgfpt/tune/tune_doc.hpp>

namespace {

using nlohmann::json;

TEST(DescriptorDoc, EveryKeyAndParameterIsDescribed) {
  const std::vector<std::string> missing = sgfpt::io::undocumented_descriptor_keys();
  std::string list;
  for (const std::string& m : missing) list += "\n  " + m;
  EXPECT_TRUE(missing.empty()) << "describe these in src/sgfpt/io/descriptor_doc.cpp:" << list;
}

TEST(DescriptorDoc, EveryTuneKeyIsDescribed) {
  const std::vector<std::string> missing = sgfpt::tune::undocumented_tune_keys();
  std::string list;
  for (const std::string& m : missing) list += "\n  " + m;
  EXPECT_TRUE(missing.empty()) << "describe these in src/sgfpt/tune/tune_doc.cpp:" << list;
}

TEST(DescriptorDoc, CommittedFileIsTheGeneratedOne) {
  const std::string path = std::string(SGFPT_SOURCE_DIR) + "/docs/descriptor.md";
  const std::string committed = cli_test::slurp(path);
  ASSERT_FALSE(committed.empty()) << path;
  EXPECT_TRUE(committed == sgfpt::tune::schema_reference())
      << path << " is stale: run `cmake --build --preset release --target descriptor-doc`";
}

class DescriptorDocCli : public cli_test::ScratchTest {};

TEST_F(DescriptorDocCli, SchemaCommandPrintsTheReference) {
  const cli_test::Result r = sgfpt("schema");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, sgfpt::tune::schema_reference());
  // Both parts, the tune's after the experiment's.
  EXPECT_EQ(r.out.find(sgfpt::io::descriptor_reference()), 0u);
  EXPECT_NE(r.out.find("\n## The tune descriptor\n"), std::string::npos);
}

// Every key of a descriptor that sets every section (the fully soft adaptive example, with the
// tuner on) appears in the reference, by its last pointer component.
TEST(DescriptorDoc, ExampleDescriptorKeysAppear) {
  const std::string doc = sgfpt::io::descriptor_reference();
  const json resolved = sgfpt::io::to_json(sgfpt::io::parse_descriptor(sgfpt::descriptor_cases::base_descriptor()));
  const json flat = resolved.flatten();
  int checked = 0;
  for (const auto& [pointer, value] : flat.items()) {
    const std::string last = pointer.substr(pointer.rfind('/') + 1);
    if (!last.empty() && std::isdigit(static_cast<unsigned char>(last[0]))) continue;  // an index
    // A key of the descriptor's own tables, or a kind's parameter in its kind's table.
    const bool found = doc.find("/" + last + "`") != std::string::npos ||
                       doc.find("| `" + last + "` |") != std::string::npos;
    EXPECT_TRUE(found) << pointer;
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

TEST(DescriptorDoc, EveryRegisteredKindHasASection) {
  const std::string doc = sgfpt::io::descriptor_reference();
  std::vector<std::string> names;
  for (auto list : {sgfpt::plant_names(), sgfpt::law_names(), sgfpt::sigmoid_names(),
                    sgfpt::membership_names(), sgfpt::integrator_names()})
    names.insert(names.end(), list.begin(), list.end());
  EXPECT_GE(names.size(), 12u);
  for (const std::string& n : names) EXPECT_NE(doc.find("### `" + n + "`"), std::string::npos) << n;
  // Defaults come from the schema, not from the text: the paper's D = 0.3 and Euler step 1e-4.
  EXPECT_NE(doc.find("| `D` | number | `0.3` |"), std::string::npos);
  EXPECT_NE(doc.find("| `step` | number | `0.0001` | > 0 |"), std::string::npos);
}

// Every option of every subcommand's --help, as `--name` in docs/cli.md.
TEST_F(DescriptorDocCli, CliPageNamesEveryCommandAndOption) {
  const std::string page = cli_test::slurp(std::string(SGFPT_SOURCE_DIR) + "/docs/cli.md");
  ASSERT_FALSE(page.empty());
  const std::regex subcommand(R"(^  ([a-z]+) {2,})"), option(R"((--[a-z][a-z-]*))");
  const cli_test::Result top = sgfpt("--help");
  ASSERT_EQ(top.status, 0);
  std::vector<std::string> commands;
  std::istringstream lines(top.out.substr(top.out.find("Subcommands:")));
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, subcommand)) commands.push_back(m[1]);
  }
  EXPECT_GE(commands.size(), 7u);
  commands.push_back("fuzzy export");
  int options = 0;
  for (const std::string& c : commands) {
    if (c != "fuzzy") {
      EXPECT_NE(page.find("## `sgfpt " + c), std::string::npos) << c;
    }
    const cli_test::Result help = sgfpt(c + " --help");
    ASSERT_EQ(help.status, 0) << c;
    for (std::sregex_iterator it(help.out.begin(), help.out.end(), option), end; it != end; ++it) {
      const std::string name = (*it)[1];
      if (name == "--help") continue;
      EXPECT_NE(page.find("`" + name), std::string::npos) << "sgfpt " << c << " " << name;
      ++options;
    }
  }
  EXPECT_GT(options, 20);
}

// Relative links of the README and docs/ name files of the repository (the pages must stand
// on their own in a clone).
TEST(Docs, RelativeLinksExist) {
  namespace fs = std::filesystem;
  const fs::path root(SGFPT_SOURCE_DIR);
  std::vector<fs::path> pages{root / "README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  const std::regex link(R"(\]\(([^)#\s]+)(#[^)]*)?\))");
  int checked = 0;
  for (const fs::path& page : pages) {
    const std::string text = cli_test::slurp(page);
    for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
      const std::string target = (*it)[1];
      if (target.find("://") != std::string::npos) continue;
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page << ": " << target;
      EXPECT_EQ(target.find("shared/"), std::string::npos) << page << ": " << target;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

// Every page a source, script or page names as docs/NAME.md exists, and every docs/model.md
// section cited as "model.md §N" is a heading of it (the code cites them for its equations).
TEST(Docs, CitedPagesAndSectionsExist) {
  namespace fs = std::filesystem;
  const fs::path root(SGFPT_SOURCE_DIR);
  const std::string model = cli_test::slurp(root / "docs/model.md");
  std::set<std::string> sections;
  const std::regex heading(R"((?:^|\n)#{2,3} (\d+(?:\.\d+)?)\.? )");
  for (std::sregex_iterator it(model.begin(), model.end(), heading), end; it != end; ++it)
    sections.insert((*it)[1]);
  EXPECT_TRUE(sections.contains("4.2") && sections.contains("13")) << sections.size();
  const std::regex page(R"(docs/([a-z_]+)\.md)"), section(R"(model\.md §(\d+(?:\.\d+)?))");
  int pages = 0, cited = 0;
  for (const char* dir : {"src", "integrators", "examples", "tests", "docs", "scripts", "cmake",
                          "benchmarks", "fuzz", "experiments"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".md" && ext != ".sh" &&
                                   ext != ".txt" && ext != ".cmake" && ext != ".json" && ext != ".in"))
        continue;
      const std::string text = cli_test::slurp(e.path());
      for (std::sregex_iterator it(text.begin(), text.end(), page), end; it != end; ++it, ++pages)
        EXPECT_TRUE(fs::exists(root / "docs" / ((*it)[1].str() + ".md"))) << e.path() << ": " << (*it)[0];
      for (std::sregex_iterator it(text.begin(), text.end(), section), end; it != end; ++it, ++cited)
        EXPECT_TRUE(sections.contains((*it)[1])) << e.path() << ": " << (*it)[0];
    }
  }
  EXPECT_GT(pages, 50);
  EXPECT_GT(cited, 50);
}

}  // namespace
