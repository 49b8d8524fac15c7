// Positive and negative static checks of every concept.
#include <jampack/jampack.hpp>

using namespace jampack;

static_assert(PairPotential<harmonic<double>> && PairPotential<hertzian<long double>> && PairPotential<power_law<>>);
static_assert(!PairPotential<double>);
static_assert(Dispersity<monodisperse<>> && Dispersity<bidisperse<>> && Dispersity<polydisperse<long double>>);
static_assert(!SwappableDispersity<monodisperse<>>, "equal spheres have nothing to swap");
static_assert(SwappableDispersity<bidisperse<>> && SwappableDispersity<polydisperse<>>);
static_assert(Boundary<periodic_box<2>> && Boundary<lees_edwards_box<3, long double>>);
static_assert(!ShearableBoundary<periodic_box<3>>, "a periodic box has no strain");
static_assert(ShearableBoundary<lees_edwards_box<2>> && VolumeControlledBoundary<lees_edwards_box<3>>);
static_assert(NeighborPolicy<all_pairs, periodic_box<3>>);
static_assert(NeighborPolicy<cell_list<2>, lees_edwards_box<2>>);
static_assert(NeighborPolicy<verlet_list<3, long double>, lees_edwards_box<3, long double>>);
static_assert(RealScalar<double> && RealScalar<long double> && !RealScalar<int>);
