// Lattice (section 8.2, Listing 8.3): a procedural texture that removes fragments with discard.
// The fractional part of the texture coordinates, repeated lattice_repeat times, keeps a bar of
// width lattice_size in s or in t; the rest of each cell is a hole.
#ifndef SINTESIS_LATTICE
#define SINTESIS_LATTICE

uniform vec2 lattice_repeat;  // nVeces
uniform vec2 lattice_size;    // talla

void lattice_discard(vec2 st)
{
    float s = fract(st.s * lattice_repeat.s);
    float t = fract(st.t * lattice_repeat.t);
    if ((s > lattice_size.s) && (t > lattice_size.t)) discard;
}

#endif
