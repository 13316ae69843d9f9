#include "capillary/particles/transfers.h"

#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_for.h>

namespace capillary {

void particlesToGrid(const GridGeometry& g, const Particles& particles, const ParticleBins& bins,
                     WallGhost walls, Transfer transfer, MacVelocity& u, MacVelocity& mass) {
    const bool apic = transfer == Transfer::Apic;
    const openvdb::Coord n = g.cells();
    for (int a = 0; a < 3; ++a) {
        mass.comp[a] = u.comp[a]->deepCopy();
        openvdb::tree::LeafManager<openvdb::FloatTree> leaves(u.comp[a]->tree());
        openvdb::tree::LeafManager<openvdb::FloatTree> massLeaves(mass.comp[a]->tree());
        tbb::parallel_for(leaves.leafRange(), [&](const auto& range) {
            ParticleBins::Reader reader = bins.reader();
            for (auto leafIt = range.begin(); leafIt; ++leafIt) {
                auto& massLeaf = massLeaves.leaf(leafIt.pos());
                for (auto it = leafIt->beginValueOn(); it; ++it) {
                    const openvdb::Coord c = it.getCoord();
                    // Face position in index space: c − ½e_a.
                    openvdb::Vec3d xf = c.asVec3d();
                    xf[a] -= 0.5;
                    double sumW = 0, sumWU = 0;
                    openvdb::Coord lo = c.offsetBy(-1, -1, -1), hi = c.offsetBy(1, 1, 1);
                    hi[a] = c[a];  // along a only cells c−e_a and c can reach the face
                    for (int i = lo[0]; i <= hi[0]; ++i)
                        for (int j = lo[1]; j <= hi[1]; ++j)
                            for (int k = lo[2]; k <= hi[2]; ++k) {
                                // A cell beyond a wall holds the images of the cell it
                                // mirrors; across a wall u continues by its ghost (header).
                                const openvdb::Coord cell(i, j, k), source = g.mirrorInside(cell);
                                bool flip[3];
                                double sign = 1;
                                for (int b = 0; b < 3; ++b) {
                                    flip[b] = cell[b] != source[b];
                                    if (flip[b] && (walls == WallGhost::NoSlip || b == a))
                                        sign = -sign;
                                }
                                auto [pb, pe] = reader.range(source);
                                for (int p = pb; p < pe; ++p) {
                                    openvdb::Vec3d s =
                                        g.worldToIndex(openvdb::Vec3d(particles.position[p]));
                                    for (int b = 0; b < 3; ++b)  // the walls at −½ and n − ½
                                        if (flip[b])
                                            s[b] = (cell[b] < 0 ? -1.0 : 2.0 * n[b] - 1) - s[b];
                                    const double w =
                                        hat(s[0] - xf[0]) * hat(s[1] - xf[1]) * hat(s[2] - xf[2]);
                                    if (w <= 0) continue;
                                    double v = particles.velocity[p][a];
                                    if (apic) {
                                        // The image's C is S C M (S the ghost's sign on
                                        // component a, M the reflection), r = x_f − x_image.
                                        const openvdb::Mat3s& C = particles.affine[p];
                                        for (int e = 0; e < 3; ++e)
                                            v += C(a, e) * (flip[e] ? -1 : 1) * (xf[e] - s[e]) *
                                                 g.dx();
                                    }
                                    sumW += w;
                                    sumWU += w * sign * v;
                                }
                            }
                    it.setValue(sumW > 0 ? float(sumWU / sumW) : 0.f);
                    massLeaf.setValueOnly(it.pos(), float(sumW));
                }
            }
        });
    }
}

void gridToParticles(const GridGeometry& g, const MacVelocity& uNew, const MacVelocity& uOld,
                     WallGhost walls, Transfer transfer, double flipRatio, Particles& particles) {
    const double invDx = 1.0 / g.dx();
    const bool apic = transfer == Transfer::Apic;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, particles.size(), 1024), [&](const auto& r) {
        MacSampler sNew(uNew, g, walls), sOld(uOld, g, walls);
        for (size_t p = r.begin(); p < r.end(); ++p) {
            const openvdb::Vec3d s = g.worldToIndex(openvdb::Vec3d(particles.position[p]));
            openvdb::Vec3f& v = particles.velocity[p];
            if (apic) {
                openvdb::Mat3s C;
                for (int a = 0; a < 3; ++a) {
                    openvdb::Vec3d grad;
                    v[a] = float(sNew.component(a, s, &grad));
                    for (int b = 0; b < 3; ++b) C(a, b) = float(grad[b] * invDx);
                }
                particles.affine[p] = C;
            } else {
                for (int a = 0; a < 3; ++a) {
                    const double un = sNew.component(a, s), uo = sOld.component(a, s);
                    v[a] = float(flipRatio * (v[a] + un - uo) + (1 - flipRatio) * un);
                }
            }
        }
    });
}

}  // namespace capillary
