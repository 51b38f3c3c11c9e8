#pragma once
// The drive chain as the firmware sees it: the PC/104 contract's DAC facts
// (protocol/contract.h), named in the firmware's namespace.
#include "protocol/contract.h"

namespace piezo::firmware {

using protocol::codeToVolts;
using protocol::kDacBits;
using protocol::kDacMax;
using protocol::kVoltMax;
using protocol::kVoltMin;
using protocol::kVoltsPerCode;
using protocol::voltsToCode;

}  // namespace piezo::firmware
