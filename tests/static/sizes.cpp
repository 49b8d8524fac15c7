// "Leave out what a scene does not need": empty policies add no bytes to a scene.
#include <jampack/jampack.hpp>

using namespace jampack;

namespace {
// the layout a hand-written scene of harmonic equal spheres in a sheared box would have
template <int Dim>
struct minimal_layout {
  lees_edwards_box<Dim> box;
  harmonic<> potential;
};
}  // namespace

static_assert(std::is_empty_v<monodisperse<>> && std::is_empty_v<all_pairs> && std::is_empty_v<null_observer>);
static_assert(sizeof(scene<harmonic<>, monodisperse<>, lees_edwards_box<2>, all_pairs>) == sizeof(minimal_layout<2>),
              "monodisperse sizes and all_pairs must cost no bytes in a scene");
static_assert(sizeof(scene<harmonic<>, monodisperse<>, lees_edwards_box<3>, all_pairs>) == sizeof(minimal_layout<3>));
static_assert(sizeof(scene<harmonic<>, monodisperse<>, periodic_box<3>, all_pairs>) <
              sizeof(scene<harmonic<>, monodisperse<>, lees_edwards_box<3>, all_pairs>),
              "a periodic box carries no strain or tilt");
static_assert(sizeof(harmonic<>) == sizeof(double), "a potential stores its energy scale only");
