#pragma once
// `vfsim check` with or without the deck's own plugin libraries.
//
// A deck is code: `[plugins] load` and `[plugins] paths` name native libraries that run when
// they are loaded, under `vfsim check` as under `vfsim run`. With the deck's libraries not
// allowed (`vfsim check --no-deck-plugins`, or VFSIM_NO_DECK_PLUGINS=1 in the environment for
// every command), only the plugins of the default folders (next to the executable,
// VFSIM_PLUGIN_PATH) are loaded; the check then validates everything that does not need the
// skipped libraries and says what it skipped.
#include <string>
#include <vector>

#include "input/deck.hpp"
#include "plugins/loader.hpp"

namespace vfsim {

/// Whether the environment forbids deck-named libraries (VFSIM_NO_DECK_PLUGINS set, not "0").
bool deck_plugins_forbidden_by_environment();

/// The libraries and folders a deck's [plugins] names ("load: lib.so", "paths: dir"), as written.
std::vector<std::string> deck_plugin_entries(Deck& deck);

/// What a check without the deck's libraries did.
struct DeckCheck {
    bool complete = false;                ///< every type the deck names was loaded: the full check ran
    std::vector<std::string> not_loaded;  ///< the deck's [plugins] entries, not loaded
    std::vector<std::string> skipped;     ///< "deck:line:col: type 'x'" of types no loaded plugin has
};

/// Loads the deck's libraries into `pm` (when `allow_deck_plugins`) and validates the deck as
/// `vfsim check` does (throws vfsim::Error with file:line:col). Without them: when every type
/// the deck names is registered, the full check; otherwise the kernel sections and the mesh,
/// with the types it could not check in `skipped`.
DeckCheck check_deck(PluginManager& pm, Deck& deck, bool allow_deck_plugins);

/// A deck with [plugins] entries is refused when deck-named libraries are forbidden (a run
/// cannot proceed without them); the message names the entries and the environment variable.
void refuse_deck_plugins_if_forbidden(Deck& deck);

}  // namespace vfsim
