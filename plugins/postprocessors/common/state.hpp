#pragma once
/// @file state.hpp
/// Checkpoint state of the postprocessors (Postprocessor::save_state / load_state), header-only.
///
/// Encoding: a tag string naming the postprocessor and its state version, then the members
/// in a fixed order, each as its raw bytes (host byte order; the kernel refuses a checkpoint
/// of the other byte order). Doubles therefore come back bit for bit, so a restarted run
/// reports exactly what the uninterrupted run reports. Vectors are a u64 length + elements,
/// strings a u64 length + bytes. A state that is truncated, too long or carries another tag
/// is refused with vfsim::Error.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <vfsim/error.hpp>

namespace vfsim::post {

class StateWriter {
public:
    explicit StateWriter(const std::string& tag) { text(tag); }
    template <class T>
    requires std::is_trivially_copyable_v<T>
    void pod(const T& v) { out_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
    template <class T>
    void vec(const std::vector<T>& v) {
        pod(static_cast<std::uint64_t>(v.size()));
        if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
    }
    void text(const std::string& s) {
        pod(static_cast<std::uint64_t>(s.size()));
        out_ += s;
    }
    const std::string& bytes() const { return out_; }

private:
    std::string out_;
};

class StateReader {
public:
    /// Checks the tag; `who` names the postprocessor in error messages.
    StateReader(const std::string& in, const std::string& tag, std::string who) : in_(in), who_(std::move(who)) {
        if (in.empty()) fail("the checkpoint holds no state for it");
        const std::string t = text();
        if (t != tag) fail("the checkpoint state is '" + t + "', expected '" + tag + "'");
    }
    template <class T>
    requires std::is_trivially_copyable_v<T> T pod() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, in_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    template <class T>
    std::vector<T> vec() {
        const auto n = pod<std::uint64_t>();
        if (n > (in_.size() - pos_) / sizeof(T)) fail("the checkpoint state is truncated");
        std::vector<T> v(static_cast<size_t>(n));
        if (n) std::memcpy(v.data(), in_.data() + pos_, sizeof(T) * v.size());
        pos_ += sizeof(T) * v.size();
        return v;
    }
    std::string text() {
        const auto n = pod<std::uint64_t>();
        need(n);
        std::string s = in_.substr(pos_, static_cast<size_t>(n));
        pos_ += static_cast<size_t>(n);
        return s;
    }
    /// Call after the last member: refuses trailing bytes.
    void done() const {
        if (pos_ != in_.size()) fail("the checkpoint state has " + std::to_string(in_.size() - pos_) + " extra bytes");
    }

private:
    void need(std::uint64_t n) const {
        if (n > in_.size() - pos_) fail("the checkpoint state is truncated");
    }
    [[noreturn]] void fail(const std::string& what) const { throw Error(who_ + ": cannot restart: " + what); }
    const std::string& in_;
    std::string who_;
    size_t pos_ = 0;
};

}  // namespace vfsim::post
