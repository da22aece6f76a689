<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse"><integer name="reflectance" value="2"/></bsdf></shape></scene>
