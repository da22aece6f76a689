<!-- expect: overflow a float -->
<scene version="3.0.0"><emitter type="constant"><spectrum name="radiance" value="3e38"/></emitter></scene>
