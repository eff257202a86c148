#include "io/source/stream_decoder.hpp"

#include <type_traits>

#include "io/source/data_source.hpp"

namespace sins::io {

void StreamDecoder::decode(const QByteArray& chunk, SampleBatch& batch) {
  events_.clear();
  decoder_.feed(reinterpret_cast<const std::uint8_t*>(chunk.constData()),
                static_cast<std::size_t>(chunk.size()), events_);
  for (const wire::Event& event : events_) {
    std::visit(
        [&batch](const auto& e) {
          using T = std::decay_t<decltype(e)>;
          if constexpr (std::is_same_v<T, wire::ImuEvent>)
            batch.imu.push_back(e.sample);
          else if constexpr (std::is_same_v<T, wire::MagEvent>)
            batch.mag.push_back(e.sample);
          else if constexpr (std::is_same_v<T, wire::DeviceInfoEvent>)
            batch.device_info.push_back(e.info);
          else if constexpr (std::is_same_v<T, wire::AckEvent>)
            batch.acks.push_back(e);
          else if constexpr (std::is_same_v<T, wire::CalibrationEvent>)
            batch.calibrations.push_back(e);
          // CommandEvent: host-to-device frames echoed back are not the host's business.
        },
        event);
  }
  batch.decoder = decoder_.counters();
}

}  // namespace sins::io
