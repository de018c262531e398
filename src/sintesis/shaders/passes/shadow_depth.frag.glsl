// Depth only: the fixed pipeline writes gl_FragCoord.z into the shadow map.
void main()
{
}
