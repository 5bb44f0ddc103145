// Writes the fixture of tests/rcss/librcsc_say.tsv: say messages that librcsc itself encodes
// (ball, pass, offside line, defence line) from seeded random values, with what librcsc decodes
// from them, so that our codec is tested against the real thing offline. Build and run with
// tools/librcsc-say/make-fixture LIBRCSC_PREFIX (librcsc as tools/build-helios installs it).
#include <rcsc/common/audio_codec.h>
#include <rcsc/player/say_message_builder.h>

#include <cstdio>
#include <random>
#include <string>

namespace {

std::mt19937_64 rng(20261223);
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

void ball() {
  const rcsc::Vector2D pos(uniform(-56, 56), uniform(-38, 38)), vel(uniform(-3.5, 3.5), uniform(-3.5, 3.5));
  std::string m;
  if (!rcsc::BallMessage(pos, vel).appendTo(m)) return;
  rcsc::Vector2D p, v;
  rcsc::AudioCodec::i().decodeStr5ToPosVel(m.substr(1), &p, &v);
  std::printf("ball\t%.17g\t%.17g\t%.17g\t%.17g\t%s\t%.17g\t%.17g\t%.17g\t%.17g\n", pos.x, pos.y, vel.x,
              vel.y, m.c_str(), p.x, p.y, v.x, v.y);
}

void pass() {
  const int receiver = std::uniform_int_distribution<int>(1, 11)(rng);
  const rcsc::Vector2D target(uniform(-56, 56), uniform(-38, 38)), pos(uniform(-52, 52), uniform(-34, 34)),
      vel(uniform(-3, 3), uniform(-3, 3));
  std::string m;
  if (!rcsc::PassMessage(receiver, target, pos, vel).appendTo(m)) return;
  int unum = 0;
  rcsc::Vector2D t, p, v;
  rcsc::AudioCodec::i().decodeStr4ToUnumPos(m.substr(1, 4), &unum, &t);
  rcsc::AudioCodec::i().decodeStr5ToPosVel(m.substr(5), &p, &v);
  std::printf(
      "pass\t%d\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%s\t%d\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%."
      "17g\n",
      receiver, target.x, target.y, pos.x, pos.y, vel.x, vel.y, m.c_str(), unum, t.x, t.y, p.x, p.y, v.x,
      v.y);
}

void line(bool offside) {
  const double x = offside ? uniform(8, 54) : uniform(-54, -8);
  std::string m;
  const bool ok = offside ? rcsc::OffsideLineMessage(x).appendTo(m) : rcsc::DefenseLineMessage(x).appendTo(m);
  if (!ok) {
    std::printf("%s\t%.17g\t-\t-\n", offside ? "offside" : "defense", x);  // librcsc says nothing
    return;
  }
  const double rate = rcsc::AudioCodec::i().decodeCharToPercentage(m[1]);
  // librcsc decodes a defence line as 52 + 42 * rate, which no x it encodes gives back: the
  // inverse of its encoder is -52 + 42 * rate.
  const double back = offside ? rate * (52.0 - 10.0) + 10.0 : rate * (-10.0 + 52.0) - 52.0;
  std::printf("%s\t%.17g\t%s\t%.17g\n", offside ? "offside" : "defense", x, m.c_str(), back);
}

}  // namespace

int main() {
  for (int i = 0; i < 200; ++i) {
    ball();
    pass();
    line(true);
    line(false);
  }
}
