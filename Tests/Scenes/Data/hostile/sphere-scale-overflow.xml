<!-- expect: overflow a float -->
<scene version="3.0.0"><shape type="sphere"><transform name="to_world"><scale value="1e30"/></transform></shape></scene>
