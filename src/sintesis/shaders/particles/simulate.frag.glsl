// Transform feedback discards rasterisation; the linker still wants a fragment stage.
out vec4 frag_color;

void main() {
    frag_color = vec4(0.0);
}
