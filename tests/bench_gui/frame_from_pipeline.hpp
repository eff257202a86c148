#pragma once
// FusionSample (core/pipeline) -> FusionFrame (what the main window plots), for the bench's
// stand-in worker.
#include "core/pipeline/fusion_pipeline.hpp"
#include "ui/model/fusion_frame.hpp"

namespace sins::benchgui {

ui::GateState gateState(ahrs::GateDecision d);
ui::FusionFrame frameFromPipeline(const pipeline::FusionSample& s, const ImuSample& imu);

}  // namespace sins::benchgui
