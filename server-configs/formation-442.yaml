# A 4-4-2 formation for `agent --players 11` (the default; another file: --formation FILE).
# Spots are in metres in our own coordinates: our goal at x = -52.5, theirs at +52.5, y from
# -34 to 34 (the server mirrors them for the team on the right). Each player stands at its
# spot before kick-off and after goals (inside our half, as the referee requires), and while
# the ball is in play it holds its spot shifted toward the ball: x + follow.x * ball x,
# y + follow.y * ball y, never behind back_line. Once the ball is past back_line, the players
# at home on it (within 2 m: the back four) drop to 4 m goal side of the ball, down to x = -47,
# and narrow toward the goal by up to a half; the others hold back_line.
# Each field number has a role (agent/team/roles): what it does when it is not the one at the
# ball.
name: 4-4-2
goalkeeper: 1        # the uniform number that joins as goalie (0: none)
follow: {x: 0.6, y: 0.4}
back_line: -35       # the penalty area's edge: the line the back four hold until the ball passes it
spots:
  1: [-50, 0]        # goalkeeper
  2: [-35, -22]      # defenders, on the back line
  3: [-35, -7]
  4: [-35, 7]
  5: [-35, 22]
  6: [-22, -22]      # midfielders
  7: [-23, -7]
  8: [-23, 7]
  9: [-22, 22]
  10: [-1, -10.5]    # forwards; the field player nearest the centre spot takes our kick-offs
  11: [-12, 8]
roles: {2: defender, 3: defender, 4: defender, 5: defender,
        6: midfielder, 7: midfielder, 8: midfielder, 9: midfielder, 10: forward, 11: forward}
