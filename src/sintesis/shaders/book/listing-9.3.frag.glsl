// Listing 9.3: fragment shader that computes the convolution with a 3x3 filter (section 9.2, eq 9.1).
//
// The application computes, once, the offsets and the weights (already divided). sintesis fills
// desplazamiento, a vec2 array whose length is a square k*k, with the offsets of the k x k
// neighbourhood, row by row from the top left, in texture units: (dx / width, dy / height),
// one texel being 1/width (the book writes 1/(anchoImagen - 1); sintesis samples texel centres).
// filtro, the weights in the same order, comes from the user:
//
//     sintesis image shader book:listing-9.3 in.png -o out.png --set filtro=blur
//     sintesis image shader book:listing-9.3 in.png -o out.png --set filtro=0,1,0,1,-4,1,0,1,0
//
// blur, sharpen and edges are the filters of Table 9.1. Outside the image the texture's wrap
// mode decides what is read (section 6.2.2): clamp to the edge unless --wrap says otherwise.
// The opacity is filtered too, as printed; sintesis's own convolution keeps the centre's.

const int tallaFiltro = 9;  // erratum: the book prints "const int tallaFiltro 9;" (the "=" is missing)

uniform vec2 desplazamiento[tallaFiltro];
uniform float filtro[tallaFiltro];

uniform sampler2D imagen;

in vec2 coordenadaTextura;
out vec4 colorFragmento;

void main()
{
    int i;
    vec4 suma = vec4(0.0);

    for (i = 0; i < tallaFiltro; i++)
    {
        vec4 aux = texture(imagen,  // erratum: the book prints "textura", which GLSL does not have
                           coordenadaTextura.st + desplazamiento[i]);
        suma = suma + (aux * filtro[i]);
    }

    colorFragmento = suma;
}
