// The behaviour sets a study brain can install at run time (`klopfdog brain
// --study-sets FILE`, docs/study.md). A set pairs the configuration a person trains
// with and the one used while they search for each US (paper §6.1): for the natural
// set these differ, since the back buttons are the CS while training and the chin
// stands in for "back pressed" as sit's US.
//
//   sets:
//     natural:   {training: natural-training.yaml, finding_us: natural.yaml}
//     unnatural: {training: unnatural.yaml, finding_us: unnatural.yaml}
//   start: natural            # optional; the first set when absent
//
// Plain data; core/config/ reads the file (load_study_sets in config_file.hpp).
#pragma once

#include <string>
#include <vector>

#include "klopfdog/core/brain_config.hpp"

namespace klopfdog::core {

struct StudySet {
  std::string name;
  std::string training_file;  // as written in the sets file (relative to it), for the trial marks
  std::string finding_file;
  BrainConfig training;
  BrainConfig finding;
};

struct StudySets {
  std::vector<StudySet> sets;
  std::size_t start = 0;  // index of the set installed at start

  const StudySet* find(const std::string& name) const;  // nullptr when absent
};

// One brain a study can install: a set's training brain, or one behaviour of it alone
// while the person searches for that behaviour's US.
struct StudyVariant {
  std::string set;
  bool finding_us = false;
  std::string action;       // finding US: the behaviour alone; "" for training
  std::string config_file;  // as the sets file names it
  std::string us;           // the trial CSV's `us`: the US in forward, sit, backward order, joined by '+'
  BrainConfig brain;
};

// Every variant of every set: its training brain, then each behaviour alone.
std::vector<StudyVariant> study_variants(const StudySets& sets);

// A finding-US trial's brain: the set's finding configuration with the neuron of
// `action` alone, as one behaviour is installed at a time (§6.1.1). Throws
// std::invalid_argument when the set has no such action.
BrainConfig finding_us_brain(const BrainConfig& finding, const std::string& action);

// The US of the brain's neurons in the order of `actions` (absent actions are
// skipped), joined by '+': the trial CSV's `us` column.
std::string joined_us(const BrainConfig& brain, const std::vector<std::string>& actions);

}  // namespace klopfdog::core
