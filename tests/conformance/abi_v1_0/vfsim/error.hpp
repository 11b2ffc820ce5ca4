#pragma once
/// @file error.hpp
/// Configuration and input errors: one exception type whose message is a full, readable
/// paragraph (what is wrong, where — file:line:col when known — and what would be valid).
#include <stdexcept>
#include <string>

namespace vfsim {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what);
    ~Error() override;  // key function: one type_info shared by kernel and plugins
};

}  // namespace vfsim
