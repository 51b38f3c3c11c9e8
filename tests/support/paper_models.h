#pragma once
// The paper's models as the suites use them, typed once: eq. (1), the transfer function
// identified from the step test (DAC codes -> sensor counts, seconds), as a
// TransferFunction and as the NUM/DEN text piezoctl takes. Header-only over
// ident/transfer_function.h, so the ident suites (which link nothing but piezo_ident) can
// use it too; control::paperModel() is the same model for code that links piezo_control.
#include "ident/transfer_function.h"

namespace piezo::test {

/// Eq. (1), G(s) = (-0.024 s + 5.7117e-4) / (s^2 + 0.0277 s + 4.3183e-4), with an optional
/// input delay in seconds.
inline ident::TransferFunction eq1(double delay = 0.0) {
    return {{-0.024, 5.7117e-4}, {1.0, 0.0277, 4.3183e-4}, delay};
}

/// Eq. (1) as `piezoctl --model` and parseTransferFunction take it.
inline constexpr const char* kEq1Text = "-0.024,5.7117e-4/1,0.0277,4.3183e-4";

}  // namespace piezo::test
