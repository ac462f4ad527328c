// The touch sensors' fields, which every sample type names alike: hal::SensorSample, the
// link's openr::LinkSample and LCM's lcmt_sensor_sample each carry head_touch,
// back_front_touch, back_middle_touch, back_rear_touch (raw AD values) and chin (the chin
// switch), in hal::TouchSensor's order. Every conversion between them copies the five here,
// so a touch sensor added to the samples is added once.
#pragma once

namespace klopfdog::hal {

// The raw AD values as they are; the chin switch as closed (non-zero) or open, in the
// target's own type (bool, or LCM's boolean 0/1).
template <class From, class To>
void copy_touch_sensors(const From& from, To& to) noexcept {
  to.head_touch = from.head_touch;
  to.back_front_touch = from.back_front_touch;
  to.back_middle_touch = from.back_middle_touch;
  to.back_rear_touch = from.back_rear_touch;
  to.chin = from.chin != 0;
}

}  // namespace klopfdog::hal
