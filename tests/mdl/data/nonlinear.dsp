// nonlinear.mdl written by hand with Faust's mi.lib (the test's reference, faust -double).
// Outputs: the positions of a, c, d and e.
import("stdfaust.lib");

RoutingLinkToMass(pla, plg, saa, sag, aba, abb, qb, qc, scc, scg, bwc, bwd, sdd, sdg, cud, cue,
                  see, seg) =
  plg + sag + scg + sdg + seg,
  pla + saa + aba,
  abb + qb,
  qc + scc + bwc,
  bwd + sdd + cud,
  cue + see;

masses = mi.ground(0), mi.mass(1, 0, 0, -0.01), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0),
         mi.mass(2, 0, 0, 0), mi.mass(1, 0, 0, 0);

RoutingMassToLink(g, a, b, c, d, e) =
  a, g,  a, g,  a, b,  b, c,  c, g,  c, d,  d, g,  d, e,  e, g,
  a, c, d, e;

links = mi.nlPluck(0.02, 0.05, 0, -0.01, 0),
        mi.spring(0.0005, -0.01, 0),
        mi.spring(0.01, -0.01, 0),
        mi.nlSpringDamper2(0.01, 0.5, 0.001, 0, 0),
        mi.springDamper(0.003, 0.001, 0, 0),
        mi.nlBow(0.005, 0.01, 0, 0, 0),
        mi.spring(0.001, 0, 0),
        mi.nlSpringDamper3(0.004, 2, 0.0002, 0, 0),
        mi.spring(0.002, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _, _, _) ~ par(i, 18, _)
          : par(i, 18, !), _, _, _, _;
