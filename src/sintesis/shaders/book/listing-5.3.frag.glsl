// Listing 5.3: Phong shading — the fragment stage: Listing 5.1 once per fragment.
// As printed, the interpolated N, L and V are not renormalised, although phong()
// assumes unit vectors: between the vertices they are slightly shorter than 1,
// which darkens the highlight a little on a coarse mesh and not visibly on a
// fine one. normalize() on each would make it exact.

// Fragment shader ----------------------------------------------
uniform vec4 Ka, Kd, Ks; // material
uniform float alfa;
uniform vec4 La, Ld, Ls; // fuente de luz

in vec3 N, L, V;
out vec4 colorFragmento;

// phong(N, L, V) reads the uniforms above, so it comes after them.
#include "listing-5.1.glsl"

void main()
{
    colorFragmento = phong(N, L, V);
}
