<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="dielectric"><float name="specular_reflectance" value="2"/><float name="specular_transmittance" value="2"/></bsdf></shape></scene>
