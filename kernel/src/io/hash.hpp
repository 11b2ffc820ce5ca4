#pragma once
/// @file hash.hpp
/// FNV-1a, 64 bit: a small, dependency-free hash for recognising content again (a restart
/// checks that the deck, the mesh and the timeseries it continues are the ones it left). Not
/// a cryptographic hash: it detects accidents, not tampering.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

namespace vfsim {

class Fnv1a64 {
public:
    static constexpr std::uint64_t offset_basis = 14695981039346656037ull;
    static constexpr std::uint64_t prime = 1099511628211ull;

    void bytes(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        std::uint64_t h = h_;
        for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * prime;
        h_ = h;
    }
    void text(std::string_view s) {
        value(static_cast<std::uint64_t>(s.size()));  // so that "ab","c" differs from "a","bc"
        bytes(s.data(), s.size());
    }
    /// The object representation of a number (host byte order: a hash, not a file format).
    template <class T>
    requires std::is_arithmetic_v<T>
    void value(T x) { bytes(&x, sizeof x); }
    template <class T>
    requires std::is_arithmetic_v<T>
    void values(const std::vector<T>& v) {
        value(static_cast<std::uint64_t>(v.size()));
        bytes(v.data(), v.size() * sizeof(T));
    }
    std::uint64_t digest() const { return h_; }

private:
    std::uint64_t h_ = offset_basis;
};

}  // namespace vfsim
