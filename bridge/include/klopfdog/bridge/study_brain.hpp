// A brain whose behaviour set the experimenter swaps at run time (`klopfdog brain
// --study-sets`, docs/study.md): each set's training brain and each of its
// finding-US brains (one behaviour alone) is built at start, so that a swap asked
// for on BRAIN_SELECT only starts another prepared brain afresh.
//
// Real-time rule: after construction neither on_update() nor select() allocates.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/core/study_sets.hpp"

namespace klopfdog::bridge {

class StudyBrain {
 public:
  // Throws std::invalid_argument when a configuration names what the body lacks.
  StudyBrain(const core::StudySets& sets, BrainSink& sink);

  void on_update(const lcmt_sensor_frame& update) noexcept { active_->node->on_update(update); }

  // Installs what `request` asks for, or refuses it and keeps the running brain;
  // the answer to publish on BRAIN_INSTALLED, filled in place.
  const lcmt_brain_installed& select(const lcmt_brain_select& request) noexcept;
  // What runs now, as the brain announces it at start (request -1).
  const lcmt_brain_installed& announcement() noexcept;

  BrainNode& active() noexcept { return *active_->node; }
  const BrainNode& active() const noexcept { return *active_->node; }
  long long installs() const noexcept { return installs_; }

 private:
  struct Variant {
    std::string set, action, config, us;
    std::int8_t phase = 0;
    std::unique_ptr<BrainNode> node;
  };
  void add(const core::StudyVariant& variant, BrainSink& sink);
  Variant* find(const std::string& set, std::int8_t phase, const std::string& action) noexcept;
  const lcmt_brain_installed& answer(std::int64_t request, const char* refusal) noexcept;

  std::vector<Variant> variants_;
  Variant* active_ = nullptr;
  lcmt_brain_installed answer_;
  long long installs_ = 0;
};

}  // namespace klopfdog::bridge
