#include "protocol/scpi_error.h"

#include "math/enum_names.h"

namespace piezo::protocol {

constexpr math::EnumName<ScpiError> kScpiErrorMessages[] = {
    {ScpiError::None, "No error"},
    {ScpiError::CommandError, "Command error"},
    {ScpiError::SyntaxError, "Syntax error"},
    {ScpiError::DataTypeError, "Data type error"},
    {ScpiError::ParameterNotAllowed, "Parameter not allowed"},
    {ScpiError::MissingParameter, "Missing parameter"},
    {ScpiError::UndefinedHeader, "Undefined header"},
    {ScpiError::HeaderSuffixOutOfRange, "Header suffix out of range"},
    {ScpiError::ExecutionError, "Execution error"},
    {ScpiError::CommandProtected, "Command protected"},
    {ScpiError::SettingsConflict, "Settings conflict"},
    {ScpiError::DataOutOfRange, "Data out of range"},
    {ScpiError::IllegalParameterValue, "Illegal parameter value"},
    {ScpiError::QueueOverflow, "Queue overflow"},
    {ScpiError::InputBufferOverrun, "Input buffer overrun"},
    {ScpiError::WatchdogExpired, "Watchdog expired"},
    {ScpiError::EmergencyStop, "Emergency stop"},
    {ScpiError::MoveArrived, "On target"},
    {ScpiError::StateRecalled, "Saved state"},
    {ScpiError::TargetOutOfReach, "Target out of reach"},
};

const char* scpiErrorMessage(ScpiError e) {
    return math::nameOf(kScpiErrorMessages, e, "Unknown error");
}

std::string ScpiErrorEntry::render() const {
    std::string s = std::to_string(static_cast<int>(code));
    s += ",\"";
    s += scpiErrorMessage(code);
    if (!detail.empty()) {
        s += "; ";
        for (char c : detail)
            s += (c == '"') ? '\'' : c;  // keep the string quotable
    }
    s += '"';
    return s;
}

}  // namespace piezo::protocol
