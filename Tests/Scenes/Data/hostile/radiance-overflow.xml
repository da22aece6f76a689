<!-- expect: overflow a float -->
<scene version="3.0.0"><shape type="sphere"><emitter type="area"><rgb name="radiance" value="1e30"/></emitter></shape></scene>
