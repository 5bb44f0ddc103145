#pragma once
// Ways to watch a replay: text frames for terminals and a self-contained HTML page.
#include <cstddef>
#include <string>
#include <string_view>

#include "simplesoccer/replay.hpp"

namespace simplesoccer {

// One frame as text: a status line, then the field with walls '#', goal mouths '[' and ']', the
// centre line ':', the centre circle '.', the ball 'o', West players a-k, East players A-K, and
// '@' where a player stands on the ball. `ansi` adds colours.
std::string render_frame(const Replay& r, std::size_t frame, bool ansi);

// A page that needs nothing but a browser: the replay is embedded as JSON, drawn on a canvas,
// with play/pause, a tick slider and a speed selector.
std::string html_page(const Replay& r);

// A JSON string that is also safe inside a <script> element: quotes, backslashes and control
// characters escaped, and <, > and & as \u00XX, so no text can close the element; UTF-8 passes
// through but for U+2028 and U+2029, which would end a JavaScript line.
std::string json_string(std::string_view s);

}  // namespace simplesoccer
