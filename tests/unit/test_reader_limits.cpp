// What fuzzing the readers found (tests/fuzz): every input is refused with a vfsim::Error
// that says why, never with another exception, a runaway allocation or a deep recursion.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include <vfsim/error.hpp>

#include "input/deck.hpp"

using Catch::Matchers::Contains;
using vfsim::Deck;

namespace {

const std::string base = "[params]\nv = 1.3\n\n[[region]]\ncells = \"cover\"\n";

Deck with(const std::string& override_text) { return Deck::parse(base, "deck.toml", {override_text}); }

// [params] p0 .. p<levels-1>, each `p<i> = ` + form(p<i+1>), and p<levels> = last. Written with
// a stream: GCC 12 at -O3 reports a bogus -Wrestrict on chains of string additions.
std::string params_chain(int levels, const char* form, const std::string& last) {
    std::ostringstream s;
    s << "[params]\n";
    for (int i = 0; i < levels; ++i) {
        std::string line = form;
        std::string next = "p";
        next += std::to_string(i + 1);
        for (auto at = line.find('@'); at != std::string::npos; at = line.find('@', at + next.size()))
            line.replace(at, 1, next);
        s << "p" << i << " = " << line << "\n";
    }
    s << "p" << levels << " = " << last << "\n";
    return s.str();
}

}  // namespace

TEST_CASE("overrides: indices and text the TOML parser refuses", "[deck][limits]") {
    // std::stoul used to throw std::out_of_range past the deck layer.
    CHECK_THROWS_AS(with("region.99999999999999999999999.cells=x"), vfsim::Error);
    CHECK_THROWS_WITH(with("region.99999999999999999999999.cells=x"),
                      Contains("index 99999999999999999999999 is out of range") && Contains("has 1 entries"));
    // A bare value that is not UTF-8 used to escape as toml::parse_error.
    CHECK_THROWS_AS(with("region.0.cells=\xff\xfe"), vfsim::Error);
    CHECK_THROWS_WITH(with("region.0.cells=\xff\xfe"), Contains("neither TOML nor a plain string"));
    // Keys are not seen by the TOML parser; one that is not UTF-8 would break the resolved deck.
    CHECK_THROWS_WITH(with("region.0.\xc3=1"), Contains("is not valid UTF-8"));
    CHECK(with("region.0.\xc3\xa9t\xc3\xa9=1").root()["region"][0]["\xc3\xa9t\xc3\xa9"].value<int>() == 1);
}

TEST_CASE("references: bounded text, copies and depth", "[deck][limits]") {
    // Each level doubles the text: 2^30 bytes unless bounded.
    const std::string doubling = params_chain(30, "\"${@}${@}\"", "\"xxxxxxxx\"");
    CHECK_THROWS_WITH(Deck::parse(doubling, "d.toml"), Contains("gives a string longer than 1048576 bytes"));

    // Arrays of exact references to arrays: 2^30 copied values unless bounded.
    const std::string copies = params_chain(30, "[\"${@}\", \"${@}\"]", "[1, 2]");
    CHECK_THROWS_WITH(Deck::parse(copies, "c.toml"), Contains("copy more than 100000 values"));

    // A long chain of params used to overflow the stack (one frame set per level).
    const std::string chain = params_chain(3000, "\"${@}\"", "1.0");
    CHECK_THROWS_WITH(Deck::parse(chain, "chain.toml"), Contains("nested more than 100 deep"));

    // Ordinary use stays far from the limits.
    const std::string ok = params_chain(50, "\"${@}\"", "2.5") + "[x]\ny = \"${p0}\"\n";
    CHECK(Deck::parse(ok, "ok.toml").root()["x"]["y"].value<double>() == 2.5);
}

TEST_CASE("the resolved deck stays valid TOML whatever the overrides hold", "[deck][limits]") {
    // Control characters in an override (here in a bare-string value) used to be copied into a
    // comment line of the resolved deck, which TOML forbids.
    Deck d = with(
        "region.0.cells=a\x01"
        "b");
    const std::string text = d.resolved_text();
    CHECK_THAT(text, Contains("# --set region.0.cells=a\\u0001b"));
    CHECK_NOTHROW(toml::parse(std::string_view(text), std::string_view("resolved.toml")));
    CHECK(toml::parse(std::string_view(text), std::string_view("resolved.toml")) == d.root());
}
