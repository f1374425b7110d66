// strings.mdl written by hand with Faust's mi.lib (the test's reference, faust -double), after
// mi-gen~'s compute_string, compute_stiff_string and compute_chain (migen-integrated.genexpr)
// and its proxies (migen-proxies.genexpr): a point between two masses is at the weighted sum
// of their positions and shares its force among them by the same weights.
// Inputs: the forces of in1 (on the string at 0.3: 0.1 on the fixed s0, 0.9 on s1) and in2
// (on h). Outputs: the string at 0.8, the stiff string at 0.5 (t2), the chain at 0.75, h.
import("stdfaust.lib");

RoutingLinkToMass(sr0a, sr0b, sr1a, sr1b, sr2a, sr2b,
                  tr0a, tr0b, tr1a, tr1b, tr2a, tr2b, tr3a, tr3b,
                  ts0a, ts0b, ts1a, ts1b, ts2a, ts2b, ts3a, ts3b, ts4a, ts4b,
                  cr0a, cr0b, cr1a, cr1b, cz0a, cz0b, cz1a, cz1b, cz2a, cz2b,
                  hga, hgb, aa, ab, csa, csb, pa, pb, f1, f2) =
  sr0a,
  sr0b + sr1a + 0.5 * csa + 0.9 * f1,
  sr1b + sr2a + 0.5 * csa,
  sr2b,
  tr0a + ts0a + ts1a,
  tr0b + tr1a + ts0b + ts2a,
  tr1b + tr2a + ts1b + ts3a + 0.6 * pa,
  tr2b + tr3a + ts2b + ts4a + 0.4 * pa,
  tr3b + ts3b + ts4b,
  cr0a + cz0a + aa,
  cr0b + cr1a + cz1a,
  cr1b + cz2a + csb,
  cz0b + cz1b + cz2b,
  hgb + ab,
  hga + pb + f2;

masses = mi.ground(0), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0), mi.ground(0),
         mi.ground(0), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0),
         mi.ground(0),
         mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0), mi.mass(1, 0, 0, 0), mi.ground(0),
         mi.ground(0), mi.mass(20, 0, 0, 0);

RoutingMassToLink(s0, s1, s2, s3, t0, t1, t2, t3, t4, c0, c1, c2, cg, g, h) =
  s0, s1,  s1, s2,  s2, s3,
  t0, t1,  t1, t2,  t2, t3,  t3, t4,
  t0, t1,  t0, t2,  t1, t3,  t2, t4,  t3, t4,
  c0, c1,  c1, c2,  c0, cg,  c1, cg,  c2, cg,
  h, g,  c0, g,  0.5 * s1 + 0.5 * s2, c2,  0.6 * t2 + 0.4 * t3, h,
  0.6 * s2 + 0.4 * s3, t2, 0.5 * c1 + 0.5 * c2, h;

links = par(i, 3, mi.springDamper(0.1, 0.001, 0, 0)),
        par(i, 4, mi.springDamper(0.05, 0.0005, 0, 0)),
        par(i, 5, mi.spring(0.01, 0, 0)),
        par(i, 2, mi.springDamper(0.08, 0.0002, 0, 0)),
        par(i, 3, mi.damper(0.001, 0, 0)),
        mi.springDamper(0.5, 0.0001, 0, 0),
        mi.springDamper(0.01, 0.001, 0, 0),
        mi.spring(0.02, 0, 0),
        mi.nlPluck(0.05, 5, 0, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _, _, _) ~ par(i, 42, _)
          : par(i, 42, !), _, _, _, _;
