<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="conductor"><float name="specular_reflectance" value="1.01"/></bsdf></shape></scene>
