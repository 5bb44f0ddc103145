#include "view/page.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "brain/text_io.hpp"
#include "run_folder/run_folder.hpp"
#include "simplesoccer/render.hpp"

namespace view {

std::vector<PlayerCycle> load_cycles(const std::filesystem::path& path) {
  const run_folder::Table t = run_folder::Table::read(path);
  std::vector<PlayerCycle> out(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (const char* column : {"estimated_x", "estimated_y", "ball_distance", "ball_direction",
                               "goal_distance", "goal_direction", "support"})
      if (const double v = t.number(r, column); !std::isfinite(v) || std::abs(v) > 1e4)
        throw std::runtime_error(path.string() + ":" + std::to_string(t.line_number(r)) + ": column '" +
                                 column + "': " + brain::printable(t.text(r, column), 30) +
                                 " is not a finite number within 10 km");
    PlayerCycle& c = out[r];
    const auto bounded = [&](const char* column, long long hi) {
      const long long v = t.integer(r, column);
      if (v < 0 || v > hi)
        throw std::runtime_error(path.string() + ":" + std::to_string(t.line_number(r)) + ": column '" +
                                 column + "': " + std::to_string(v) + " is outside 0.." + std::to_string(hi));
      return static_cast<int>(v);
    };
    c.cycle = bounded("cycle", 100000000);
    c.estimated_x = t.number(r, "estimated_x");
    c.estimated_y = t.number(r, "estimated_y");
    c.ball_seen = t.integer(r, "ball_seen") != 0;
    c.ball_distance = t.number(r, "ball_distance");
    c.ball_direction = t.number(r, "ball_direction");
    c.goal_seen = t.integer(r, "goal_seen") != 0;
    c.goal_distance = t.number(r, "goal_distance");
    c.goal_direction = t.number(r, "goal_direction");
    c.source = t.text(r, "source");
    c.rule = bounded("rule", 65535);
    c.action = t.text(r, "action");
    c.support = t.number(r, "support");
    c.commands = t.text(r, "commands");
  }
  return out;
}

namespace {

using simplesoccer::json_string;

long cm(double metres) { return std::lround(metres * 100); }

void write_json(std::ostream& o, const GameLog& log, const std::vector<PlayerCycle>& cycles,
                const std::string& title) {
  o << "{\"title\":" << json_string(title) << ",\"teams\":[" << json_string(log.team_l) << ","
    << json_string(log.team_r) << "],\"modes\":[";
  for (std::size_t i = 0; i < log.modes.size(); ++i) o << (i ? "," : "") << json_string(log.modes[i]);
  o << "],\"shows\":[";
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const Show& s = log.shows[i];
    o << (i ? "," : "") << '[' << s.time << ',' << cm(s.ball_x) << ',' << cm(s.ball_y) << ',' << s.mode << ','
      << s.score_l << ',' << s.score_r << ",[";
    for (std::size_t p = 0; p < s.players.size(); ++p) {
      const LoggedPlayer& q = s.players[p];
      o << (p ? "," : "") << (q.side == 'l' ? q.unum : -q.unum) << ',' << cm(q.x) << ',' << cm(q.y) << ','
        << std::lround(q.body);
    }
    o << "]]";
  }
  o << "],\"ours\":{";
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const PlayerCycle& c = cycles[i];
    char buf[160];
    std::snprintf(buf, sizeof buf, "\"%d\":[%ld,%ld,%d,%.2f,%.1f,%d,%.2f,%.1f,", c.cycle, cm(c.estimated_x),
                  cm(c.estimated_y), c.ball_seen, c.ball_distance, c.ball_direction, c.goal_seen,
                  c.goal_distance, c.goal_direction);
    o << (i ? "," : "") << buf << json_string(c.source) << ',' << c.rule << ',' << json_string(c.action)
      << ',' << std::lround(c.support * 1000) << ',' << json_string(c.commands) << ']';
  }
  o << "}}";
}

const char* const kHead = R"JS(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>rcssserver game</title>
<style>
body{font-family:sans-serif;background:#202020;color:#eee;margin:0}
canvas{display:block}
#bar{margin:8px;display:flex;gap:12px;align-items:center}
#slider{width:520px}
#state,#why{margin:4px 8px;font-family:monospace;white-space:pre}
</style></head><body>
<canvas id="field"></canvas>
<div id="bar"><button id="play">Pause</button><input id="slider" type="range" min="0" value="0">
<label>speed <select id="speed"><option>1</option><option selected>10</option><option>25</option><option>50</option><option>100</option></select> cycles/s</label></div>
<div id="state"></div><div id="why"></div>
<script id="game" type="application/json">)JS";

// Field drawing to scale (metres): 105 x 68, centre circle 9.15, penalty areas 16.5 x 40.32, goal
// areas 5.5 x 18.32, goals 14.02 wide and 2.44 deep; a 5 m margin; 8 px per metre.
const char* const kTail = R"JS(</script>
<script>
"use strict";
const G = JSON.parse(document.getElementById("game").textContent);
const S = 8, MX = 57.5, MY = 39, canvas = document.getElementById("field"), g = canvas.getContext("2d");
canvas.width = 115 * S; canvas.height = 78 * S;
const slider = document.getElementById("slider"), button = document.getElementById("play");
slider.max = G.shows.length - 1;
let index = 0, playing = true, timer = null;
const X = x => (x + MX) * S, Y = y => (y + MY) * S;
function line(x1, y1, x2, y2) { g.beginPath(); g.moveTo(X(x1), Y(y1)); g.lineTo(X(x2), Y(y2)); g.stroke(); }
function box(x1, y1, x2, y2) { g.strokeRect(X(x1), Y(y1), (x2 - x1) * S, (y2 - y1) * S); }
function field() {
  g.fillStyle = "#2e8b3a"; g.fillRect(0, 0, canvas.width, canvas.height);
  g.strokeStyle = "#fff"; g.lineWidth = 2;
  box(-52.5, -34, 52.5, 34); line(0, -34, 0, 34);
  g.beginPath(); g.arc(X(0), Y(0), 9.15 * S, 0, 2 * Math.PI); g.stroke();
  box(-52.5, -20.16, -36, 20.16); box(36, -20.16, 52.5, 20.16);
  box(-52.5, -9.16, -47, 9.16); box(47, -9.16, 52.5, 9.16);
  g.fillStyle = "#ddd"; g.fillRect(X(-54.94), Y(-7.01), 2.44 * S, 14.02 * S); g.fillRect(X(52.5), Y(-7.01), 2.44 * S, 14.02 * S);
}
function player(id, x, y, body) {
  const a = body * Math.PI / 180, r = 1.2 * S;
  g.fillStyle = id > 0 ? "#ffd21f" : "#e0303a";
  g.beginPath(); g.arc(X(x), Y(y), r, 0, 2 * Math.PI); g.fill();
  g.strokeStyle = "#000"; g.lineWidth = 2;
  g.beginPath(); g.moveTo(X(x) + Math.cos(a) * r * 0.45, Y(y) + Math.sin(a) * r * 0.45);
  g.lineTo(X(x) + Math.cos(a) * r * 1.6, Y(y) + Math.sin(a) * r * 1.6); g.stroke();
  g.fillStyle = "#000"; g.font = "9px sans-serif"; g.textAlign = "center"; g.textBaseline = "top";
  g.fillText(String(Math.abs(id)), X(x), Y(y) + r + 1);
}
const f1 = v => v.toFixed(1), f2 = v => v.toFixed(2);
function why(o, truth) {
  if (!o) return "";
  const seen = (s, d, a) => s ? f2(d) + " m at " + f1(a) + " deg" : "unseen";
  const acted = o[8] === "rule" ? "rule " + o[9] + " (" + o[10] + ") fired with support " + (o[11] / 1000).toFixed(3)
                                : o[8] === "default" ? "no rule: the default action" : o[8];
  const at = truth ? "true (" + f2(truth[0]) + ", " + f2(truth[1]) + ")   " : "";
  return at + "estimate (" + f2(o[0] / 100) + ", " + f2(o[1] / 100) + ")   ball " + seen(o[2], o[3], o[4]) +
         "   goal " + seen(o[5], o[6], o[7]) + "\n" + acted + "   sent " + (o[12] || "nothing");
}
function show(i) {
  index = i; slider.value = i;
  const s = G.shows[i], p = s[6], ours = G.ours[String(s[0])];
  field();
  let truth = null;  // our player: left number 1
  for (let k = 0; k < p.length; k += 4) {
    player(p[k], p[k + 1] / 100, p[k + 2] / 100, p[k + 3]);
    if (p[k] === 1) truth = [p[k + 1] / 100, p[k + 2] / 100];
  }
  if (ours) {
    g.strokeStyle = "#00e5ff"; g.lineWidth = 2;
    g.beginPath(); g.arc(X(ours[0] / 100), Y(ours[1] / 100), 1.2 * S, 0, 2 * Math.PI); g.stroke();
  }
  g.fillStyle = "#fff"; g.strokeStyle = "#000"; g.lineWidth = 1;
  g.beginPath(); g.arc(X(s[1] / 100), Y(s[2] / 100), 0.7 * S, 0, 2 * Math.PI); g.fill(); g.stroke();
  const last = G.shows[G.shows.length - 1][0];
  document.getElementById("state").textContent = "cycle " + s[0] + " / " + last + "   " + G.modes[s[3]] + "   " +
      (G.teams[0] || "left") + " " + s[4] + " - " + s[5] + " " + (G.teams[1] || "right");
  document.getElementById("why").textContent = why(ours, truth);
  document.body.dataset.cycle = String(s[0]);
}
function schedule() {
  clearInterval(timer);
  if (playing) timer = setInterval(() => {
    if (index + 1 < G.shows.length) show(index + 1); else { playing = false; button.textContent = "Play"; schedule(); }
  }, 1000 / Number(document.getElementById("speed").value));
}
function toggle() {
  if (!playing && index + 1 >= G.shows.length) show(0);
  playing = !playing; button.textContent = playing ? "Pause" : "Play"; schedule();
}
button.onclick = toggle;
slider.oninput = () => show(Number(slider.value));
document.getElementById("speed").onchange = schedule;
document.addEventListener("keydown", e => {
  const step = e.shiftKey ? 10 : 1;
  if (e.key === "ArrowRight") show(Math.min(G.shows.length - 1, index + step));
  else if (e.key === "ArrowLeft") show(Math.max(0, index - step));
  else if (e.key === " ") toggle();
  else return;
  e.preventDefault();
});
document.title = G.title;
const wanted = /cycle=(\d+)/.exec(location.hash);
let start = 0;
if (wanted) {
  playing = false; button.textContent = "Play";
  while (start + 1 < G.shows.length && G.shows[start][0] < Number(wanted[1])) start++;
}
show(start); schedule();
document.body.dataset.drawn = String(G.shows.length);
document.body.dataset.loadMs = String(Math.round(performance.now()));  // page start to first frame
</script></body></html>
)JS";

}  // namespace

std::string game_page(const GameLog& log, const std::vector<PlayerCycle>& cycles, const std::string& title) {
  std::ostringstream out;
  out << kHead;
  write_json(out, log, cycles, title);
  out << kTail;
  return out.str();
}

}  // namespace view
