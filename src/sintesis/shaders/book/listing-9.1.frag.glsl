// Listing 9.1: fragment shader that changes the brightness of an image (section 9.1.1).
// alfa = 1 leaves the image as it is, > 1 brightens it, < 1 darkens it (Figure 9.2(b): 1.6).
//
// As printed. `color` is the fragment's colour, as glDrawPixels hands it over: sintesis
// draws one point per pixel whose vertex stage reads that pixel (image/user_points.vert.glsl).
// The opacity is multiplied too, as in the book; sintesis's own brightness keeps it.
//
//     sintesis image shader book:listing-9.1 in.png -o out.png --set alfa=1.6
//
// Section 9.1.2, the negative: replace the line in main() by  colorFragmento = 1.0 - color;

uniform float alfa;

in vec4 color;
out vec4 colorFragmento;

void main()
{
    colorFragmento = color * alfa;
}
