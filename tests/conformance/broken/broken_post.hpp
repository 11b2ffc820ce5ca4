#pragma once
// What the deliberately broken postprocessors with one column share (broken_post_*.cpp): the
// column's maximum over the run is their scalar, and that maximum (8 bytes) their checkpoint
// state, so that each is broken in exactly one way.
#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <vfsim/postprocessor.hpp>

namespace vfsim::broken {

class MaxOfColumn : public Postprocessor {
public:
    /// `column`: the one timeseries column; `scalar`: the summary key of its maximum.
    MaxOfColumn(std::string column, std::string scalar) : column_(std::move(column)), scalar_(std::move(scalar)) {}
    std::vector<std::string> columns() const override { return {column_}; }
    void finish(Results& r) override { r.scalar(scalar_, max_); }
    std::string save_state() const override { return std::string(reinterpret_cast<const char*>(&max_), sizeof max_); }
    void load_state(const std::string& s) override {
        if (s.size() == sizeof max_) std::memcpy(&max_, s.data(), sizeof max_);
    }

protected:
    /// Write the row's value and keep the maximum.
    void record(double* row, double x) {
        row[0] = x;
        max_ = std::max(max_, x);
    }

private:
    std::string column_, scalar_;
    double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace vfsim::broken
