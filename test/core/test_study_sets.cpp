// The study-sets file: the shipped one loads with both sets, and every mistake is
// refused with the file, line and key before a brain runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/study_sets.hpp"

namespace fs = std::filesystem;
using klopfdog::core::ConfigError;
using klopfdog::core::load_study_sets;

namespace {

const std::vector<std::string> kTrialOrder{"forward", "sit", "backward"};

// A sets file in a fresh folder beside copies of the shipped configurations.
std::string sets_file(const std::string& text) {
  const auto dir =
      fs::temp_directory_path() /
      ("klopfdog-study-sets-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  for (const char* file : {"natural.yaml", "natural-training.yaml", "unnatural.yaml"}) {
    fs::copy_file(fs::path(KLOPFDOG_CONFIG_DIR) / file, dir / file, fs::copy_options::overwrite_existing);
  }
  std::ofstream(dir / "sets.yaml") << text;
  return (dir / "sets.yaml").string();
}

void expect_refused(const std::string& text, int line, const std::string& key, const std::string& words) {
  const auto path = sets_file(text);
  try {
    load_study_sets(path);
    FAIL() << "accepted:\n" << text;
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

}  // namespace

TEST(StudySets, TheShippedFileHoldsBothSetsAndStartsNatural) {
  const auto study = load_study_sets(std::string(KLOPFDOG_CONFIG_DIR) + "/study-sets.yaml");
  ASSERT_EQ(study.sets.size(), 2u);
  EXPECT_EQ(study.sets[study.start].name, "natural");
  const auto* natural = study.find("natural");
  const auto* unnatural = study.find("unnatural");
  ASSERT_TRUE(natural && unnatural);
  EXPECT_EQ(study.find("neither"), nullptr);
  EXPECT_EQ(natural->training_file, "natural-training.yaml");
  EXPECT_EQ(natural->finding_file, "natural.yaml");
  // The paper's sets: training pairs the buttons with chin (natural) or head (unnatural).
  EXPECT_EQ(joined_us(natural->training, kTrialOrder), "ball+chin+chest");
  EXPECT_EQ(joined_us(natural->finding, kTrialOrder), "ball+back+chest");
  EXPECT_EQ(joined_us(unnatural->training, kTrialOrder), "chest+head+ball");
}

TEST(StudySets, AFindingTrialInstallsOneBehaviourAlone) {
  const auto study = load_study_sets(std::string(KLOPFDOG_CONFIG_DIR) + "/study-sets.yaml");
  const auto sit = finding_us_brain(study.find("unnatural")->finding, "sit");
  ASSERT_EQ(sit.neurons.size(), 1u);
  EXPECT_EQ(sit.neurons[0].action, "sit");
  EXPECT_EQ(sit.neurons[0].us, "head");
  EXPECT_EQ(sit.inputs, study.find("unnatural")->finding.inputs);
  EXPECT_THROW(finding_us_brain(sit, "forward"), std::invalid_argument);
}

TEST(StudySets, MistakesAreRefusedWithLineAndKey) {
  expect_refused("sets:\n  natural:\n    training: natural-training.yaml\n    finding: natural.yaml\n", 4,
                 "sets.natural.finding", "unknown key");
  expect_refused("sets:\n  natural:\n    training: natural-training.yaml\n", 3, "sets.natural.finding_us",
                 "missing");
  expect_refused("sets:\n  natural:\n    training: nowhere.yaml\n    finding_us: natural.yaml\n", 3,
                 "sets.natural.training", "not a readable file");
  expect_refused("sets:\n  na tural: {training: natural.yaml, finding_us: natural.yaml}\n", 2, "sets",
                 "not a set name");
  expect_refused("sets:\n  natural: {training: natural.yaml, finding_us: natural.yaml}\nstart: unnatural\n",
                 3, "start", "not one of the sets");
  expect_refused("sets: {}\n", 0, "sets", "at least one");
  expect_refused("set:\n  natural: {training: natural.yaml, finding_us: natural.yaml}\n", 1, "set",
                 "unknown key");
}

// A key that is no word threw yaml-cpp's own exception; a set or key given twice
// kept both (the second set was never found by name).
TEST(StudySets, KeysAreWordsAndGivenOnce) {
  expect_refused("sets:\n  [natural]: {training: natural.yaml, finding_us: natural.yaml}\n", 2, "sets",
                 "a key must be a word");
  expect_refused(
      "sets:\n  natural: {training: natural.yaml, finding_us: natural.yaml}\n"
      "  natural: {training: unnatural.yaml, finding_us: unnatural.yaml}\n",
      3, "sets.natural", "given twice");
  expect_refused(
      "sets:\n  natural: {training: natural.yaml, training: unnatural.yaml, finding_us: natural.yaml}\n", 2,
      "sets.natural.training", "given twice");
  expect_refused(
      "sets:\n  natural: {training: natural.yaml, finding_us: natural.yaml}\nstart: natural\nstart: x\n", 4,
      "start", "given twice");
}

// The text entry point reads what a finder supplies, and names what it does not find.
TEST(StudySets, ReadFromTextWithTheConfigurationsSupplied) {
  const auto good = "model: klopf1988\ninputs: [ball, chin]\nneurons:\n  - {action: sit, us: chin}\n";
  const auto find = [&](const std::string& name) {
    return klopfdog::core::NamedConfig{"mem/" + name,
                                       name == "a.yaml" ? std::optional<std::string>(good) : std::nullopt};
  };
  const auto study = klopfdog::core::parse_study_sets("sets:\n  s: {training: a.yaml, finding_us: a.yaml}\n",
                                                      "mem/sets.yaml", find);
  ASSERT_EQ(study.sets.size(), 1u);
  EXPECT_EQ(study.sets[0].training.inputs.size(), 2u);
  try {
    klopfdog::core::parse_study_sets("sets:\n  s: {training: a.yaml, finding_us: b.yaml}\n", "mem/sets.yaml",
                                     find);
    FAIL() << "accepted a configuration that is not there";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), "mem/sets.yaml");
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.key(), "sets.s.finding_us");
    EXPECT_NE(std::string(error.what()).find("names 'mem/b.yaml'"), std::string::npos) << error.what();
  }
}

TEST(StudySets, AMistakeInANamedConfigurationIsReportedInThatFile) {
  const auto path = sets_file("sets:\n  natural: {training: broken.yaml, finding_us: natural.yaml}\n");
  const auto broken = fs::path(path).parent_path() / "broken.yaml";
  std::ofstream(broken) << "model: klopf1988\ntau: five\n";
  try {
    load_study_sets(path);
    FAIL() << "accepted a broken configuration";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.file(), broken.lexically_normal().string());
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.key(), "tau");
  }
}
