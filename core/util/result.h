#pragma once
// Errors are values: every reader and job returns Result<T>, never throws across a module.

#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace kg::core {

enum class ErrorCode { Io, Syntax, Value, Structure, Unsupported, Invalid };

// Where and why an input was refused. line and column are 1-based; 0 means "not known".
struct Error {
    ErrorCode code = ErrorCode::Invalid;
    std::string message;
    std::string file;
    int line = 0;
    int column = 0;

    // "file:line:col: message", leaving out the parts that are not known; with a severity,
    // "file:line:col: error: message" as compilers print it.
    std::string format(std::string_view severity = {}) const;
};

// A syntax error at a place in a file (line and column 1-based), as every reader reports one.
Error syntaxError(const std::string& file, int line, int column, std::string message);

// Work stopped because its progress callback said so (the user's Cancel), and how to tell.
Error cancelledError(const std::string& file = {}, int line = 0);
bool isCancelled(const Error& error);

// Either a value or the Error that prevented it (an expected-style result; std::expected is
// not usable with clang 14 and libstdc++ 12).
template <class T> class Result {
public:
    Result(T value) : m_state(std::move(value)) {}
    Result(Error error) : m_state(std::move(error)) {}

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() & { return std::get<0>(m_state); }
    const T& value() const& { return std::get<0>(m_state); }
    T&& value() && { return std::get<0>(std::move(m_state)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    const Error& error() const { return std::get<1>(m_state); }

private:
    std::variant<T, Error> m_state;
};

// A Result for jobs that produce nothing but may fail.
struct Done {};
using Status = Result<Done>;

} // namespace kg::core
