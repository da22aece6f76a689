<!-- expect: undeclared entity -->
<scene version="3.0.0"><default name="x" value="&lol;"/></scene>
