#include "gyrocompass/hal/can_float_assembler.hpp"

#include "can_bytes.hpp"

namespace gyrocompass::hal {

void CanFloatAssembler::abandon() noexcept {
  if (in_progress_) ++dropped_;
  in_progress_ = false;
}

const CanFloatSample* CanFloatAssembler::push(CanFloatFrame which, const CanFrame& frame) noexcept {
  if (frame.fd || frame.len != kCanClassicMaxData) {
    ++malformed_;
    abandon();
    return nullptr;
  }
  const auto position = static_cast<std::uint8_t>(which);
  if (which == CanFloatFrame::kGyroXY) {
    abandon();
    in_progress_ = true;
  } else if (!in_progress_ || position != next_) {
    abandon();
    return nullptr;
  }
  const bool big = config_.byte_order == CanByteOrder::kBig;
  const std::uint8_t* d = frame.data.data();
  switch (which) {
    case CanFloatFrame::kGyroXY:
      sample_.gyro_rad_s[0] = detail::get_float(d, big);
      sample_.gyro_rad_s[1] = detail::get_float(d + 4, big);
      break;
    case CanFloatFrame::kGyroZStatus:
      sample_.gyro_rad_s[2] = detail::get_float(d, big);
      sample_.status = d[4];
      sample_.sequence = d[5];
      break;
    case CanFloatFrame::kAccelXY:
      sample_.accel_m_s2[0] = detail::get_float(d, big);
      sample_.accel_m_s2[1] = detail::get_float(d + 4, big);
      break;
    case CanFloatFrame::kAccelZTemperature:
      sample_.accel_m_s2[2] = detail::get_float(d, big);
      sample_.temperature_centi_c = static_cast<std::int16_t>(detail::get_u16(d + 4, big));
      in_progress_ = false;
      if (d[6] != sample_.sequence) {
        ++dropped_;
        return nullptr;
      }
      ++messages_;
      return &sample_;
  }
  next_ = static_cast<std::uint8_t>(position + 1);
  return nullptr;
}

}  // namespace gyrocompass::hal
