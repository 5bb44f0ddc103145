#include "simplesoccer/render.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace simplesoccer {
namespace {

const char* const kReset = "\x1b[0m";

char background(const Replay& r, int x, int y) {
  const int top = r.centre_y() - r.goal_width / 2;
  const int bottom = r.centre_y() + r.goal_width / 2;
  const bool mouth = y >= top && y <= bottom;
  if (x == -1) return mouth ? '[' : '#';
  if (x == r.length) return mouth ? ']' : '#';
  if (y == -1 || y == r.width) return '#';
  const double d = std::hypot(x - r.centre_x(), y - r.centre_y());
  if (std::abs(d - r.centre_circle_radius) < 0.5) return '.';
  return x == r.centre_x() ? ':' : ' ';
}

// Index of the first player in cell (x, y), or -1.
int player_at(const Frame& f, int x, int y) {
  for (std::size_t p = 0; p < f.players.size(); ++p)
    if (f.players[p].cell == Cell{x, y}) return static_cast<int>(p);
  return -1;
}

char player_letter(const Replay& r, int p) {
  int rank = 0;  // position of p within its team
  for (int q = 0; q < p; ++q) rank += r.teams[q] == r.teams[p] ? 1 : 0;
  return static_cast<char>((r.teams[p] == Side::West ? 'a' : 'A') + rank);
}

void put_cell(std::ostringstream& out, const Replay& r, const Frame& f, int x, int y, bool ansi) {
  const int p = player_at(f, x, y);
  const bool ball = f.ball == Cell{x, y};
  if (p >= 0) {
    const char* colour = r.teams[p] == Side::West ? "\x1b[1;34m" : "\x1b[1;31m";
    if (ansi)
      out << colour << (ball ? "\x1b[43m" : "") << player_letter(r, p) << kReset;
    else
      out << (ball ? '@' : player_letter(r, p));
  } else if (ball) {
    out << (ansi ? "\x1b[1;33mo\x1b[0m" : "o");
  } else {
    const char c = background(r, x, y);
    if (ansi && c != ' ')
      out << "\x1b[32m" << c << kReset;
    else
      out << c;
  }
}

}  // namespace

std::string render_frame(const Replay& r, std::size_t frame, bool ansi) {
  const Frame& f = r.frames.at(frame);
  std::ostringstream out;
  out << "tick " << f.tick << '/' << r.frames.back().tick << "   west " << f.score[0] << " - " << f.score[1]
      << " east";
  if (f.kicker >= 0) out << "   kick by " << player_letter(r, f.kicker);
  if (f.goal_for >= 0) out << "   GOAL " << (f.goal_for == 0 ? "west" : "east");
  if (frame + 1 == r.frames.size()) out << "   end: " << r.end_reason;
  out << (ansi ? "\x1b[K\n" : "\n");  // ANSI: clear the rest of a longer previous status line
  for (int y = -1; y <= r.width; ++y) {
    for (int x = -1; x <= r.length; ++x) put_cell(out, r, f, x, y, ansi);
    out << '\n';
  }
  return out.str();
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto u = static_cast<unsigned char>(c);
    if (u == 0xe2 && s.substr(i + 1, 2) == "\x80\xa8") {  // U+2028 and U+2029 end a JavaScript line
      out += "\\u2028";
      i += 2;
    } else if (u == 0xe2 && s.substr(i + 1, 2) == "\x80\xa9") {
      out += "\\u2029";
      i += 2;
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f || c == '<' || c == '>' || c == '&') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

void write_json(std::ostringstream& out, const Replay& r) {
  out << "{\"length\":" << r.length << ",\"width\":" << r.width << ",\"goalWidth\":" << r.goal_width
      << ",\"circle\":" << r.centre_circle_radius << ",\"end\":" << json_string(r.end_reason)
      << ",\"teams\":\"";
  for (const Side s : r.teams) out << (s == Side::West ? 'W' : 'E');
  out << "\",\"frames\":[";
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const Frame& f = r.frames[i];
    out << (i ? "," : "") << '[' << f.tick << ',' << f.ball.x << ',' << f.ball.y << ',' << f.score[0] << ','
        << f.score[1] << ',' << f.kicker << ',' << f.goal_for << ",[";
    for (std::size_t p = 0; p < f.players.size(); ++p)
      out << (p ? "," : "") << f.players[p].cell.x << ',' << f.players[p].cell.y << ','
          << f.players[p].facing;
    out << "]]";
  }
  out << "]}";
}

// The viewer: frame layout is [tick, ballX, ballY, scoreW, scoreE, kicker, goalFor, [x, y, facing, ...]].
const char* const kPageHead = R"JS(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>SimpleSoccer replay</title>
<style>
body{font-family:sans-serif;background:#202020;color:#eee;margin:16px}
#controls{margin:8px 0;display:flex;gap:12px;align-items:center}
#slider{width:480px}
canvas{display:block;border:1px solid #555}
</style></head><body>
<h1 style="font-size:18px;margin:0 0 8px">SimpleSoccer replay</h1>
<canvas id="field"></canvas>
<div id="controls"><button id="play">Pause</button>
<input id="slider" type="range" min="0" value="0">
<label>speed <select id="fps"><option>5</option><option selected>10</option><option>25</option><option>60</option></select> ticks/s</label>
</div>
<div><span id="tick">tick -</span> &nbsp; <span id="score"></span> &nbsp; <span id="event"></span></div>
<script id="replay" type="application/json">)JS";

const char* const kPageTail = R"JS(</script>
<script>
"use strict";
const R = JSON.parse(document.getElementById("replay").textContent);
// 14 pixels a cell, fewer for big fields (the calibrated 105 x 69) so the pitch fits a screen.
const C = Math.max(4, Math.min(14, Math.floor(1200 / (R.length + 2))));
const canvas = document.getElementById("field"), g = canvas.getContext("2d");
canvas.width = (R.length + 2) * C; canvas.height = (R.width + 2) * C;
const slider = document.getElementById("slider"), button = document.getElementById("play");
slider.max = R.frames.length - 1;
const cy = (R.width - 1) / 2, cx = (R.length - 1) / 2, half = Math.floor(R.goalWidth / 2);
let frame = 0, playing = true, timer = null;
function px(v) { return (v + 1) * C; }
function rank(p) { let n = 0; for (let q = 0; q < p; q++) if (R.teams[q] === R.teams[p]) n++; return n; }
function drawField() {
  g.fillStyle = "#555"; g.fillRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = "#2e8b3a"; g.fillRect(C, C, R.length * C, R.width * C);
  g.fillStyle = "#ddd";
  g.fillRect(0, px(cy - half), C, R.goalWidth * C); g.fillRect(px(R.length), px(cy - half), C, R.goalWidth * C);
  g.strokeStyle = "rgba(255,255,255,0.8)"; g.lineWidth = 2;
  g.beginPath(); g.moveTo(px(cx) + C / 2, C); g.lineTo(px(cx) + C / 2, px(R.width)); g.stroke();
  g.beginPath(); g.arc(px(cx) + C / 2, px(cy) + C / 2, R.circle * C, 0, 2 * Math.PI); g.stroke();
}
function drawPlayer(p, x, y, facing) {
  const mx = px(x) + C / 2, my = px(y) + C / 2, a = facing * Math.PI / 180;
  g.fillStyle = R.teams[p] === "W" ? "#3a7bff" : "#ff4040";
  g.beginPath(); g.arc(mx, my, C * 0.45, 0, 2 * Math.PI); g.fill();
  g.strokeStyle = "#fff"; g.lineWidth = 2;
  g.beginPath(); g.moveTo(mx, my); g.lineTo(mx + Math.cos(a) * C * 0.7, my + Math.sin(a) * C * 0.7); g.stroke();
  g.fillStyle = "#fff"; g.font = "9px sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
  g.fillText(String.fromCharCode((R.teams[p] === "W" ? 97 : 65) + rank(p)), mx, my);
}
function show(i) {
  frame = i; slider.value = i;
  const f = R.frames[i], pl = f[7];
  drawField();
  for (let p = 0; p * 3 < pl.length; p++) drawPlayer(p, pl[3 * p], pl[3 * p + 1], pl[3 * p + 2]);
  g.fillStyle = "#ffd700"; g.beginPath(); g.arc(px(f[1]) + C / 2, px(f[2]) + C / 2, C * 0.3, 0, 2 * Math.PI); g.fill();
  document.getElementById("tick").textContent = "tick " + f[0] + " / " + R.frames[R.frames.length - 1][0];
  document.getElementById("score").textContent = "west " + f[3] + " - " + f[4] + " east";
  let ev = f[6] >= 0 ? "GOAL " + (f[6] === 0 ? "west" : "east") : (f[5] >= 0 ? "kick" : "");
  if (i === R.frames.length - 1) ev += " end: " + R.end;
  document.getElementById("event").textContent = ev;
}
function schedule() {
  clearInterval(timer);
  if (playing) timer = setInterval(() => {
    if (frame + 1 < R.frames.length) show(frame + 1); else { playing = false; button.textContent = "Play"; schedule(); }
  }, 1000 / Number(document.getElementById("fps").value));
}
button.onclick = () => {
  if (!playing && frame + 1 >= R.frames.length) show(0);
  playing = !playing; button.textContent = playing ? "Pause" : "Play"; schedule();
};
slider.oninput = () => show(Number(slider.value));
document.getElementById("fps").onchange = schedule;
show(0); schedule();
document.body.dataset.drawn = String(R.frames.length);
</script></body></html>
)JS";

}  // namespace

std::string html_page(const Replay& r) {
  std::ostringstream out;
  out << kPageHead;
  write_json(out, r);
  out << kPageTail;
  return out.str();
}

}  // namespace simplesoccer
