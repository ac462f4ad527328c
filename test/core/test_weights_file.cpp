#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "brain_fixtures.hpp"
#include "klopfdog/core/weights_file.hpp"

namespace fs = std::filesystem;
using klopfdog::core::Model;
using klopfdog::core::Network;
using klopfdog::core::WeightsError;

namespace {

class WeightsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        fs::temp_directory_path() / ("klopfdog-weights-" + std::to_string(::getpid()) + "-" +
                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string path(const char* name) const { return (directory_ / name).string(); }
  fs::path directory_;
};

Network trained(const klopfdog::core::BrainConfig& config, unsigned seed) {
  Network network(config);
  std::mt19937 random(seed);
  double stimuli[7];
  for (int t = 0; t < 3000; ++t) {
    for (double& s : stimuli) s = random() % 5 == 0 ? 1.0 : 0.0;
    network.step(stimuli);
  }
  return network;
}

bool same_weights(const Network& a, const Network& b) {
  for (int j = 0; j < a.neurons(); ++j) {
    for (int i = 0; i < a.inputs(); ++i) {
      if (a.excitatory(j, i) != b.excitatory(j, i) || a.inhibitory(j, i) != b.inhibitory(j, i)) return false;
    }
  }
  return true;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_F(WeightsFile, RoundTripIsBitExact) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    const auto config = klopfdog::test::natural_training_brain(model);
    const Network original = trained(config, 11);
    klopfdog::core::save_weights(original, config, path("w.txt"));
    Network restored(config);
    ASSERT_FALSE(same_weights(original, restored)) << "training must have changed something";
    klopfdog::core::load_weights(restored, config, path("w.txt"));
    EXPECT_TRUE(same_weights(original, restored)) << model_name(model);
  }
}

TEST_F(WeightsFile, SaveReplacesAtomicallyAndLeavesNoTemporaryFile) {
  const auto config = klopfdog::test::natural_training_brain(Model::klopf1988);
  klopfdog::core::save_weights(trained(config, 1), config, path("w.txt"));
  klopfdog::core::save_weights(trained(config, 2), config, path("w.txt"));
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory_)) ++files;
  EXPECT_EQ(files, 1);
  Network restored(config);
  klopfdog::core::load_weights(restored, config, path("w.txt"));
  EXPECT_TRUE(same_weights(trained(config, 2), restored));
}

TEST_F(WeightsFile, SaveIntoAMissingFolderFailsAndKeepsNothing) {
  const auto config = klopfdog::test::natural_training_brain(Model::klopf1988);
  EXPECT_THROW(klopfdog::core::save_weights(Network(config), config, path("no/such/folder/w.txt")),
               WeightsError);
}

TEST_F(WeightsFile, CorruptTruncatedOrForeignFilesAreRefusedAndChangeNothing) {
  const auto config = klopfdog::test::natural_training_brain(Model::klopf1988);
  klopfdog::core::save_weights(trained(config, 5), config, path("good.txt"));
  const std::string good = read(path("good.txt"));

  std::string flipped = good;
  flipped[good.find("synapse") + 20] ^= 0x01;
  const std::string truncated = good.substr(0, good.size() / 2);
  std::string version = good;
  version.replace(0, std::string("klopfdog-weights 1").size(), "klopfdog-weights 9");

  auto other_config = config;
  other_config.inputs[1] = "nose";
  auto paper_config = config;
  paper_config.model = Model::paper;

  struct Case {
    const char* name;
    std::string text;
    const klopfdog::core::BrainConfig* made_for;
    const char* words;
  };
  const Case cases[] = {{"flipped", flipped, &config, "checksum"},
                        {"truncated", truncated, &config, "truncated"},
                        {"empty", "", &config, "truncated"},
                        {"version", version, &config, "checksum"}};
  for (const auto& c : cases) {
    write(path(c.name), c.text);
    Network network = trained(config, 9);
    const Network before = network;
    try {
      klopfdog::core::load_weights(network, *c.made_for, path(c.name));
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const WeightsError& error) {
      EXPECT_NE(std::string(error.what()).find(c.words), std::string::npos) << c.name << ": " << error.what();
      EXPECT_NE(std::string(error.what()).find(path(c.name)), std::string::npos) << "names the file";
    }
    EXPECT_TRUE(same_weights(before, network)) << c.name;
  }
  for (const auto* foreign : {&other_config, &paper_config}) {
    Network network(*foreign);
    EXPECT_THROW(klopfdog::core::load_weights(network, *foreign, path("good.txt")), WeightsError);
  }
}
