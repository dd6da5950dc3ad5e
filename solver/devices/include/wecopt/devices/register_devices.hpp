#pragma once
// Makes the "device" section of a case file known to parse_case. Call it
// once before reading cases (the CLI, the service and the tests do); it is
// safe to call again.
//
//   "device": {"kind": "owc", "w": 3.3, "y": 3.0, "wave": {"H": 2.5, "T": 8}, ...}
//   "device": {"kind": "overtopping", "alpha": 45, "wave": {"H": 0.1, "T": 0.8}, ...}
//
// docs/devices.md lists every field with its default and range.
namespace wecopt::devices {

void register_devices();

}  // namespace wecopt::devices
