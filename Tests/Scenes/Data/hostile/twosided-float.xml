<!-- expect: must lie in [0, 1] -->
<scene version="3.0.0"><bsdf type="twosided" id="t"><bsdf type="diffuse"><float name="reflectance" value="4"/></bsdf></bsdf></scene>
