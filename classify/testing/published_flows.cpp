#include "classify/testing/published_flows.hpp"

#include <cmath>

namespace snake {

namespace {

using S = std::vector<double>;

PublishedFlow flow3(std::string name, std::string source, OdeTwin::Field f, S start = {0.1, 0.1, 0.1}) {
    return {std::move(name), std::move(source), std::move(f), std::move(start), false, false};
}

std::vector<PublishedFlow> make() {
    std::vector<PublishedFlow> v;
    const std::string sprott = "Sprott, Phys. Rev. E 50, R647 (1994)";
    // Sprott's simplest flows (case A, conservative, left out)
    v.push_back(flow3("Sprott B", sprott, [](const S& s, S& d) { d = {s[1] * s[2], s[0] - s[1], 1 - s[0] * s[1]}; }));
    v.push_back(flow3("Sprott C", sprott, [](const S& s, S& d) { d = {s[1] * s[2], s[0] - s[1], 1 - s[0] * s[0]}; }));
    v.push_back(flow3("Sprott D", sprott, [](const S& s, S& d) { d = {-s[1], s[0] + s[2], s[0] * s[2] + 3 * s[1] * s[1]}; }));
    v.push_back(flow3("Sprott E", sprott, [](const S& s, S& d) { d = {s[1] * s[2], s[0] * s[0] - s[1], 1 - 4 * s[0]}; },
                      {0.1, 0, 0}));
    v.push_back(flow3("Sprott F", sprott, [](const S& s, S& d) { d = {s[1] + s[2], -s[0] + 0.5 * s[1], s[0] * s[0] - s[2]}; }));
    v.push_back(flow3("Sprott G", sprott, [](const S& s, S& d) { d = {0.4 * s[0] + s[2], s[0] * s[2] - s[1], -s[0] + s[1]}; }));
    v.push_back(flow3("Sprott H", sprott, [](const S& s, S& d) { d = {-s[1] + s[2] * s[2], s[0] + 0.5 * s[1], s[0] - s[2]}; }));
    v.push_back(flow3("Sprott I", sprott, [](const S& s, S& d) { d = {-0.2 * s[1], s[0] + s[2], s[0] + s[1] * s[1] - s[2]}; }));
    v.push_back(flow3("Sprott J", sprott, [](const S& s, S& d) { d = {2 * s[2], -2 * s[1] + s[2], -s[0] + s[1] + s[1] * s[1]}; }));
    v.push_back(flow3("Sprott K", sprott, [](const S& s, S& d) { d = {s[0] * s[1] - s[2], s[0] - s[1], s[0] + 0.3 * s[2]}; }));
    v.push_back(flow3("Sprott L", sprott, [](const S& s, S& d) { d = {s[1] + 3.9 * s[2], 0.9 * s[0] * s[0] - s[1], 1 - s[0]}; }));
    v.push_back(flow3("Sprott M", sprott, [](const S& s, S& d) { d = {-s[2], -s[0] * s[0] - s[1], 1.7 + 1.7 * s[0] + s[1]}; }));
    v.push_back(flow3("Sprott N", sprott, [](const S& s, S& d) { d = {-2 * s[1], s[0] + s[2] * s[2], 1 + s[1] - 2 * s[2]}; }));
    v.push_back(flow3("Sprott O", sprott, [](const S& s, S& d) { d = {s[1], s[0] - s[2], s[0] + s[0] * s[2] + 2.7 * s[1]}; }));
    v.push_back(flow3("Sprott P", sprott, [](const S& s, S& d) { d = {2.7 * s[1] + s[2], -s[0] + s[1] * s[1], s[0] + s[1]}; }));
    v.push_back(flow3("Sprott Q", sprott, [](const S& s, S& d) { d = {-s[2], s[0] - s[1], 3.1 * s[0] + s[1] * s[1] + 0.5 * s[2]}; }));
    v.push_back(flow3("Sprott R", sprott, [](const S& s, S& d) { d = {0.9 - s[1], 0.4 + s[2], s[0] * s[1] - s[2]}; }));
    v.push_back(flow3("Sprott S", sprott, [](const S& s, S& d) { d = {-s[0] - 4 * s[1], s[0] + s[2] * s[2], 1 + s[0]}; }));
    // classic flows
    PublishedFlow lorenz = flow3("Lorenz (10, 28, 8/3)", "Lorenz, J. Atmos. Sci. 20, 130 (1963)", [](const S& s, S& d) {
        d = {10 * (s[1] - s[0]), s[0] * (28 - s[2]) - s[1], s[0] * s[1] - 8.0 / 3.0 * s[2]};
    }, {1, 1, 1});
    lorenz.classic = true;
    v.push_back(lorenz);
    v.push_back(flow3("Lorenz (16, 45.92, 4)", "Wolf, Swift, Swinney, Vastano, Physica D 16, 285 (1985)", [](const S& s, S& d) {
        d = {16 * (s[1] - s[0]), s[0] * (45.92 - s[2]) - s[1], s[0] * s[1] - 4 * s[2]};
    }, {1, 1, 1}));
    PublishedFlow rossler = flow3("Roessler (0.2, 0.2, 5.7)", "Roessler, Phys. Lett. A 57, 397 (1976)", [](const S& s, S& d) {
        d = {-s[1] - s[2], s[0] + 0.2 * s[1], 0.2 + s[2] * (s[0] - 5.7)};
    }, {1, 1, 0});
    rossler.classic = true;
    v.push_back(rossler);
    v.push_back(flow3("Roessler (0.15, 0.2, 10)", "Wolf, Swift, Swinney, Vastano, Physica D 16, 285 (1985)", [](const S& s, S& d) {
        d = {-s[1] - s[2], s[0] + 0.15 * s[1], 0.2 + s[2] * (s[0] - 10)};
    }, {1, 1, 0}));
    v.push_back(flow3("Chen (35, 3, 28)", "Chen, Ueta, Int. J. Bifurc. Chaos 9, 1465 (1999)", [](const S& s, S& d) {
        d = {35 * (s[1] - s[0]), (28 - 35) * s[0] - s[0] * s[2] + 28 * s[1], s[0] * s[1] - 3 * s[2]};
    }, {-10, 0, 37}));
    v.push_back(flow3("Lu (36, 3, 20)", "Lu, Chen, Int. J. Bifurc. Chaos 12, 659 (2002)", [](const S& s, S& d) {
        d = {36 * (s[1] - s[0]), -s[0] * s[2] + 20 * s[1], s[0] * s[1] - 3 * s[2]};
    }, {1, 1, 1}));
    PublishedFlow chua = flow3("Chua (15.6, 28, -1.143, -0.714)", "Chua, Komuro, Matsumoto, IEEE Trans. CAS 33, 1072 (1986)",
                               [](const S& s, S& d) {
                                   const double m0 = -1.143, m1 = -0.714;
                                   const double h = m1 * s[0] + 0.5 * (m0 - m1) * (std::fabs(s[0] + 1) - std::fabs(s[0] - 1));
                                   d = {15.6 * (s[1] - s[0] - h), s[0] - s[1] + s[2], -28 * s[1]};
                               }, {0.7, 0, 0});
    chua.classic = true;
    v.push_back(chua);
    PublishedFlow thomas = flow3("Thomas (b = 0.18)", "Thomas, Int. J. Bifurc. Chaos 9, 1889 (1999)", [](const S& s, S& d) {
        d = {std::sin(s[1]) - 0.18 * s[0], std::sin(s[2]) - 0.18 * s[1], std::sin(s[0]) - 0.18 * s[2]};
    }, {0.1, 0, 0});
    thomas.classic = true;
    v.push_back(thomas);
    v.push_back(flow3("Halvorsen (a = 1.27)", "Sprott, Elegant Chaos (World Scientific, 2010)", [](const S& s, S& d) {
        const double a = 1.27;
        d = {-a * s[0] - 4 * s[1] - 4 * s[2] - s[1] * s[1], -a * s[1] - 4 * s[2] - 4 * s[0] - s[2] * s[2],
             -a * s[2] - 4 * s[0] - 4 * s[1] - s[0] * s[0]};
    }, {-5, 0, 0}));
    v.push_back(flow3("Rabinovich-Fabrikant (0.87, 1.1)", "Rabinovich, Fabrikant, Sov. Phys. JETP 50, 311 (1979)",
                      [](const S& s, S& d) {
                          const double g = 0.87, a = 1.1;
                          d = {s[1] * (s[2] - 1 + s[0] * s[0]) + g * s[0], s[0] * (3 * s[2] + 1 - s[0] * s[0]) + g * s[1],
                               -2 * s[2] * (a + s[0] * s[1])};
                      }, {-1, 0, 0.5}));
    v.push_back(flow3("Aizawa", "Aizawa, Prog. Theor. Phys. 68, 64 (1982); Langford's form", [](const S& s, S& d) {
        const double a = 0.95, b = 0.7, c = 0.6, dd = 3.5, e = 0.25, f = 0.1;
        d = {(s[2] - b) * s[0] - dd * s[1], dd * s[0] + (s[2] - b) * s[1],
             c + a * s[2] - s[2] * s[2] * s[2] / 3 - (s[0] * s[0] + s[1] * s[1]) * (1 + e * s[2]) + f * s[2] * s[0] * s[0] * s[0]};
    }, {0.1, 0, 0}));
    v.push_back(flow3("Genesio-Tesi (0.44, 1.1, 1)", "Genesio, Tesi, Automatica 28, 531 (1992)", [](const S& s, S& d) {
        d = {s[1], s[2], -s[0] - 1.1 * s[1] - 0.44 * s[2] + s[0] * s[0]};
    }, {0.1, 0.1, 0.1}));
    v.push_back(flow3("Rucklidge (2, 6.7)", "Rucklidge, J. Fluid Mech. 237, 209 (1992)", [](const S& s, S& d) {
        d = {-2 * s[0] + 6.7 * s[1] - s[1] * s[2], s[0], -s[2] + s[1] * s[1]};
    }, {1, 0, 4.5}));
    v.push_back(flow3("Shimizu-Morioka (0.75, 0.45)", "Shimizu, Morioka, Phys. Lett. A 76, 201 (1980)", [](const S& s, S& d) {
        d = {s[1], s[0] - 0.75 * s[1] - s[0] * s[2], -0.45 * s[2] + s[0] * s[0]};
    }, {0.1, 0, 0}));
    v.push_back(flow3("Burke-Shaw (10, 4.272)", "Shaw, Z. Naturforsch. 36a, 80 (1981)", [](const S& s, S& d) {
        d = {-10 * (s[0] + s[1]), -s[1] - 10 * s[0] * s[2], 10 * s[0] * s[1] + 4.272};
    }, {0.6, 0, 0}));
    v.push_back(flow3("Moore-Spiegel (6, 20)", "Moore, Spiegel, Astrophys. J. 143, 871 (1966)", [](const S& s, S& d) {
        d = {s[1], s[2], -s[2] - (6 - 20 + 20 * s[0] * s[0]) * s[1] - 6 * s[0]};
    }, {0.1, 0, 0}));
    v.push_back(flow3("Hadley (Lorenz-84)", "Lorenz, Tellus A 36, 98 (1984)", [](const S& s, S& d) {
        const double a = 0.25, b = 4, F = 8, G = 1;
        d = {-s[1] * s[1] - s[2] * s[2] - a * s[0] + a * F, s[0] * s[1] - b * s[0] * s[2] - s[1] + G,
             b * s[0] * s[1] + s[0] * s[2] - s[2]};
    }, {0, 0, 1.3}));
    v.push_back(flow3("Chen-Lee (5, -10, -0.38)", "Chen, Lee, Chaos Solitons Fractals 21, 957 (2004)", [](const S& s, S& d) {
        d = {5 * s[0] - s[1] * s[2], -10 * s[1] + s[0] * s[2], -0.38 * s[2] + s[0] * s[1] / 3};
    }, {1, 1, 1}));
    v.push_back(flow3("Sprott-Linz jerk (A = 2.017)", "Sprott, Phys. Lett. A 228, 271 (1997)", [](const S& s, S& d) {
        d = {s[1], s[2], -2.017 * s[2] + s[1] * s[1] - s[0]};
    }, {0, 0, 1}));
    v.push_back(flow3("Rikitake (2, 5)", "Rikitake, Proc. Camb. Phil. Soc. 54, 89 (1958)", [](const S& s, S& d) {
        d = {-2 * s[0] + s[2] * s[1], -2 * s[1] + (s[2] - 5) * s[0], 1 - s[0] * s[1]};
    }, {1, 0, 0}));
    v.push_back(flow3("Arneodo (-5.5, 3.5, -1)", "Arneodo, Coullet, Tresser, Commun. Math. Phys. 79, 573 (1981)",
                      [](const S& s, S& d) { d = {s[1], s[2], 5.5 * s[0] - 3.5 * s[1] - s[2] - s[0] * s[0] * s[0]}; },
                      {0.2, 0.2, 0.2}));
    v.push_back(flow3("Dadras (3, 2.7, 1.7, 2, 9)", "Dadras, Momeni, Phys. Lett. A 373, 3637 (2009)", [](const S& s, S& d) {
        d = {s[1] - 3 * s[0] + 2.7 * s[1] * s[2], 1.7 * s[1] - s[0] * s[2] + s[2], 2 * s[0] * s[1] - 9 * s[2]};
    }, {1, 1, 0}));
    v.push_back(flow3("Sakarya (0.4, 0.3)", "Pehlivan, Uyaroglu, Turk. J. Elec. Eng. 18, 171 (2010)", [](const S& s, S& d) {
        d = {-s[0] + s[1] + s[1] * s[2], -s[0] - s[1] + 0.4 * s[0] * s[2], s[2] - 0.3 * s[0] * s[1]};
    }, {1, -1, 1}));
    // hyperchaotic 4-D flows
    const auto hyper = [&](std::string name, std::string source, OdeTwin::Field f, S start) {
        v.push_back({std::move(name), std::move(source), std::move(f), std::move(start), true, false});
    };
    hyper("hyperchaotic Roessler", "Roessler, Phys. Lett. A 71, 155 (1979)", [](const S& s, S& d) {
        d = {-s[1] - s[2], s[0] + 0.25 * s[1] + s[3], 3 + s[0] * s[2], -0.5 * s[2] + 0.05 * s[3]};
    }, {-10, -6, 0, 10.1});
    hyper("hyperchaotic Lorenz", "Wang, Wang, Chaos 18, 033114 (2008)", [](const S& s, S& d) {
        d = {10 * (s[1] - s[0]) + s[3], 28 * s[0] - s[1] - s[0] * s[2], s[0] * s[1] - 8.0 / 3.0 * s[2], -s[1] * s[2] - s[3]};
    }, {1, 1, 1, 1});
    hyper("hyperchaotic Chen", "Li, Tang, Chen, Int. J. Bifurc. Chaos 15, 3367 (2005)", [](const S& s, S& d) {
        d = {35 * (s[1] - s[0]) + s[3], 7 * s[0] - s[0] * s[2] + 12 * s[1], s[0] * s[1] - 3 * s[2], s[1] * s[2] + 0.5 * s[3]};
    }, {1, 1, 1, 1});
    return v;
}

}  // namespace

const std::vector<PublishedFlow>& published_flows() {
    static const std::vector<PublishedFlow> flows = make();
    return flows;
}

}  // namespace snake
