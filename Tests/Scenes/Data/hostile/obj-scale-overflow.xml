<!-- expect: overflow a float -->
<scene version="3.0.0"><shape type="obj"><string name="filename" value="missing.obj"/><transform name="to_world"><scale value="1e20"/></transform></shape></scene>
