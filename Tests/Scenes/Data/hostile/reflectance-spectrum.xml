<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse"><spectrum name="reflectance" value="3"/></bsdf></shape></scene>
