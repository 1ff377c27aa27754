// The one error-return type: a function that can fail returns Result<T> (its value, or the Diagnostic
// saying why not) or Status (nothing, or the Diagnostic). Functions that report several problems at
// once (loading, validation, drawing) keep filling a Diagnostics list.
#pragma once
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/diagnostic.h"

namespace relevo {

template <class T>
class [[nodiscard]] Result {
    static_assert(!std::is_same_v<std::remove_cvref_t<T>, Diagnostic>, "a Result holds a value or a Diagnostic, not both kinds");

public:
    Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}
    Result(Diagnostic error) : state_(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    // The value; only when ok().
    T& value() & { return std::get<0>(state_); }
    const T& value() const& { return std::get<0>(state_); }
    T&& value() && { return std::get<0>(std::move(state_)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T&& operator*() && { return std::move(*this).value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    // Why not; only when !ok().
    const Diagnostic& error() const& { return std::get<1>(state_); }
    Diagnostic&& error() && { return std::get<1>(std::move(state_)); }

    // The value, dropping the error: for a caller that only keeps whether it worked.
    std::optional<T> toOptional() && {
        if (!ok()) return std::nullopt;
        return std::optional<T>(std::move(*this).value());
    }

private:
    std::variant<T, Diagnostic> state_;
};

class [[nodiscard]] Status {
public:
    Status() = default;  // success
    Status(Diagnostic error) : error_(std::move(error)) {}

    bool ok() const { return !error_.has_value(); }
    explicit operator bool() const { return ok(); }

    // Why not; only when !ok().
    const Diagnostic& error() const& { return *error_; }
    Diagnostic&& error() && { return std::move(*error_); }

private:
    std::optional<Diagnostic> error_;
};

}  // namespace relevo
