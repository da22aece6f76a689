<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1.5"/></bsdf></shape></scene>
