// static: at rest at the origin with the configured attitude.
#include "core/sim/motion.hpp"

namespace sins::sim {
namespace {

class StaticMotion final : public Motion {
 public:
  explicit StaticMotion(const ScenarioConfig& cfg)
      : q_(quatFromDcm(dcmFromEuler(
            {cfg.roll_deg * kDegToRad, cfg.pitch_deg * kDegToRad, cfg.yaw_deg * kDegToRad}))) {}

  TruthSample at(double t_s) const override {
    TruthSample s;
    s.t_s = t_s;
    s.q_world_body = q_;
    return s;
  }

 private:
  Quat q_;
};

}  // namespace

std::unique_ptr<Motion> makeStaticMotion(const ScenarioConfig& cfg) {
  return std::make_unique<StaticMotion>(cfg);
}

}  // namespace sins::sim
