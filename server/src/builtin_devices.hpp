#pragma once
// The device kinds the server knows without any registration.
#include "wecopt/server/device_builder.hpp"

namespace wecopt::server {

// A calm rectangular tank (tank_device.cpp).
DeviceBuilder still_tank_device();

}  // namespace wecopt::server
