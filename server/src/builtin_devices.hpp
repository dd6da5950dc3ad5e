#pragma once
// The device kinds the server knows without any registration.
#include "wecopt/server/device_builder.hpp"

namespace wecopt::server {

// A calm rectangular tank (tank_device.cpp).
DeviceBuilder still_tank_device();

#ifdef WECOPT_HAVE_DEVICES
// The devices module's tanks (devices/*.cpp), built with it.
DeviceBuilder owc_device();
DeviceBuilder overtopping_device();
// The section 6.2.2 heaving buoy with a PTO damper (b_PTO).
DeviceBuilder point_absorber_device();
#endif

}  // namespace wecopt::server
