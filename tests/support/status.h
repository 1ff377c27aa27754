// GoogleTest helpers for Status and Result: ASSERT_TRUE(succeeded(f())) prints the error's line when
// it fails; failedWith(f(), ErrorCode::X) checks which error it was.
#pragma once
#include <gtest/gtest.h>

#include "core/result.h"

namespace relevo::test {

inline ::testing::AssertionResult succeeded(const Status& status) {
    if (status) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << formatDiagnostic(status.error()) << " [" << status.error().code << "]";
}

template <class T>
::testing::AssertionResult succeeded(const Result<T>& result) {
    if (result) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << formatDiagnostic(result.error()) << " [" << result.error().code << "]";
}

// Failed, and with this code.
inline ::testing::AssertionResult failedWith(const Status& status, ErrorCode code) {
    if (status) return ::testing::AssertionFailure() << "succeeded; expected " << code;
    if (status.error().code != code)
        return ::testing::AssertionFailure() << "failed with " << status.error().code << ", expected " << code << ": "
                                             << formatDiagnostic(status.error());
    return ::testing::AssertionSuccess();
}

template <class T>
::testing::AssertionResult failedWith(const Result<T>& result, ErrorCode code) {
    if (result) return ::testing::AssertionFailure() << "succeeded; expected " << code;
    if (result.error().code != code)
        return ::testing::AssertionFailure() << "failed with " << result.error().code << ", expected " << code << ": "
                                             << formatDiagnostic(result.error());
    return ::testing::AssertionSuccess();
}

// Has an error with this code.
inline bool hasErrorCode(const Diagnostics& diagnostics, ErrorCode code) {
    for (const Diagnostic& d : diagnostics)
        if (d.severity == Severity::Error && d.code == code) return true;
    return false;
}

}  // namespace relevo::test
