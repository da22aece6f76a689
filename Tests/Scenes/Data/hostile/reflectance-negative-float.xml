<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse"><float name="reflectance" value="-0.5"/></bsdf></shape></scene>
