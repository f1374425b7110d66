// meshes.mdl written by hand with Faust's mi.lib (the test's reference, faust -double), after
// mi-gen~'s compute_mesh (open, corner and closed: migen-integrated.genexpr) and its mesh
// proxies (migen-proxies.genexpr: bilinear weights of the four masses around a point). Every
// fixed mass is at 0 and stays there: one ground g stands for them all.
// Inputs: in1 (on m at 0.3, 0.6: 0.32 m1, 0.48 m4, 0.08 m2, 0.12 m5), in2 (on cm at 0.5, 0.5:
// half on cm4 and cm7). Outputs: m7, (cm4 + cm7) / 2, k4, (k3 + k6 + k4 + k7) / 4 (k6 fixed).
import("stdfaust.lib");

RoutingLinkToMass(
    m01a, m01b, m12a, m12b, m34a, m34b, m45a, m45b, m67a, m67b, m78a, m78b,
    m03a, m03b, m14a, m14b, m25a, m25b, m36a, m36b, m47a, m47b, m58a, m58b,
    aa, ab, a2a, a2b,
    c34a, c34b, c45a, c45b, c67a, c67b, c78a, c78b, c14a, c14b, c47a, c47b, c710a, c710b,
    k01a, k01b, k12a, k12b, k34a, k34b, k45a, k45b, k67a, k67b, k78a, k78b,
    k03a, k03b, k14a, k14b, k25a, k25b, k36a, k36b, k47a, k47b, k58a, k58b,
    xa, xb, ya, yb, f1, f2) =
  m01a + m03a + aa + 0.25 * yb,
  m01b + m12a + m14a + 0.25 * yb + 0.32 * f1,
  m12b + m25a + 0.08 * f1,
  m34a + m03b + m36a + 0.25 * yb,
  m34b + m45a + m14b + m47a + xa + 0.25 * yb + 0.48 * f1,
  m45b + m25b + m58a + 0.12 * f1,
  m67a + m36b,
  m67b + m78a + m47b,
  m78b + m58b + a2a,
  c34b + c45a + c14b + c47a + 0.5 * ya + 0.5 * f2,
  c67b + c78a + c47b + c710a + 0.5 * ya + 0.5 * f2,
  k01b + k12a + k14a + 0.25 * xb,
  k34a + k03b + k36a,
  k34b + k45a + k14b + k47a + 0.25 * xb,
  k45b + k25b + k58a + 0.25 * xb,
  k67b + k78a + k47b,
  ab + a2b + c34a + c45b + c67a + c78b + c14a + c710b + k01a + k12b + k67a + k78b + k03a
    + k25a + k36b + k58b;

masses = par(i, 9, mi.mass(1, 0, 0, 0)), par(i, 2, mi.mass(1, 0, 0, 0)),
         par(i, 5, mi.mass(1, 0, 0, 0)), mi.ground(0);

RoutingMassToLink(m0, m1, m2, m3, m4, m5, m6, m7, m8, cm4, cm7, k1, k3, k4, k5, k7, g) =
  m0, m1,  m1, m2,  m3, m4,  m4, m5,  m6, m7,  m7, m8,
  m0, m3,  m1, m4,  m2, m5,  m3, m6,  m4, m7,  m5, m8,
  m0, g,  m8, g,
  g, cm4,  cm4, g,  g, cm7,  cm7, g,  g, cm4,  cm4, cm7,  cm7, g,
  g, k1,  k1, g,  k3, k4,  k4, k5,  g, k7,  k7, g,
  g, k3,  k1, k4,  g, k5,  k3, g,  k4, k7,  k5, g,
  m4, 0.25 * k1 + 0.25 * k4 + 0.25 * k5,
  0.5 * cm4 + 0.5 * cm7, 0.25 * m0 + 0.25 * m1 + 0.25 * m3 + 0.25 * m4,
  m7, 0.5 * cm4 + 0.5 * cm7, k4, 0.25 * k3 + 0.25 * k4 + 0.25 * k7;

links = par(i, 12, mi.springDamper(0.05, 0.0005, 0, 0)),
        par(i, 2, mi.springDamper(0.01, 0.001, 0, 0)),
        par(i, 7, mi.springDamper(0.04, 0.0004, 0, 0)),
        par(i, 12, mi.springDamper(0.06, 0.0006, 0, 0)),
        mi.spring(0.01, 0, 0),
        mi.nlSpringDamper3(0.01, 0.02, 0.0002, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _, _, _) ~ par(i, 70, _)
          : par(i, 70, !), _, _, _, _;
