// contact.mdl written by hand with Faust's mi.lib (the test's reference, faust -double).
// Outputs: the positions of a and b.
import("stdfaust.lib");

RoutingLinkToMass(ca, cg, sa, sg, sda, sdb, db, dg) = cg + sg + dg, ca + sa + sda, sdb + db;

masses = mi.ground(0), mi.mass(1, 0, 0, -0.02), mi.mass(1, 0, 0, 0);

RoutingMassToLink(g, a, b) = a, g,  a, g,  a, b,  b, g,  a, b;

links = mi.collision(0.05, 0.05, -0.1, -0.02, 0),
        mi.spring(0.0002, -0.02, 0),
        mi.spring(0.002, -0.02, 0),
        mi.damper(0.0005, 0, 0);

process = (RoutingLinkToMass : masses : RoutingMassToLink : links, _, _) ~ par(i, 8, _)
          : par(i, 8, !), _, _;
