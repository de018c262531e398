// The normal of a displaced surface (section 8.5): the vertex normals no longer fit the moved
// vertices, so each fragment takes the normal of its own triangle from the screen-space
// derivatives of the eye-space position.
#ifndef SINTESIS_DISPLACED_NORMAL
#define SINTESIS_DISPLACED_NORMAL

// P: eye-space position; N: the interpolated normal, which says which side is the front.
vec3 displaced_normal(vec3 P, vec3 N)
{
    vec3 n = normalize(cross(dFdx(P), dFdy(P)));
    return dot(n, N) < 0.0 ? -n : n;
}

#endif
