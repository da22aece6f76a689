<!-- expect: bsdfs nest deeper than 32 -->
<scene version="3.0.0">
<shape type="sphere"><ref id="b0"/></shape>
<bsdf type="twosided" id="b0"><ref id="b1"/></bsdf>
<bsdf type="twosided" id="b1"><ref id="b2"/></bsdf>
<bsdf type="twosided" id="b2"><ref id="b3"/></bsdf>
<bsdf type="twosided" id="b3"><ref id="b4"/></bsdf>
<bsdf type="twosided" id="b4"><ref id="b5"/></bsdf>
<bsdf type="twosided" id="b5"><ref id="b6"/></bsdf>
<bsdf type="twosided" id="b6"><ref id="b7"/></bsdf>
<bsdf type="twosided" id="b7"><ref id="b8"/></bsdf>
<bsdf type="twosided" id="b8"><ref id="b9"/></bsdf>
<bsdf type="twosided" id="b9"><ref id="b10"/></bsdf>
<bsdf type="twosided" id="b10"><ref id="b11"/></bsdf>
<bsdf type="twosided" id="b11"><ref id="b12"/></bsdf>
<bsdf type="twosided" id="b12"><ref id="b13"/></bsdf>
<bsdf type="twosided" id="b13"><ref id="b14"/></bsdf>
<bsdf type="twosided" id="b14"><ref id="b15"/></bsdf>
<bsdf type="twosided" id="b15"><ref id="b16"/></bsdf>
<bsdf type="twosided" id="b16"><ref id="b17"/></bsdf>
<bsdf type="twosided" id="b17"><ref id="b18"/></bsdf>
<bsdf type="twosided" id="b18"><ref id="b19"/></bsdf>
<bsdf type="twosided" id="b19"><ref id="b20"/></bsdf>
<bsdf type="twosided" id="b20"><ref id="b21"/></bsdf>
<bsdf type="twosided" id="b21"><ref id="b22"/></bsdf>
<bsdf type="twosided" id="b22"><ref id="b23"/></bsdf>
<bsdf type="twosided" id="b23"><ref id="b24"/></bsdf>
<bsdf type="twosided" id="b24"><ref id="b25"/></bsdf>
<bsdf type="twosided" id="b25"><ref id="b26"/></bsdf>
<bsdf type="twosided" id="b26"><ref id="b27"/></bsdf>
<bsdf type="twosided" id="b27"><ref id="b28"/></bsdf>
<bsdf type="twosided" id="b28"><ref id="b29"/></bsdf>
<bsdf type="twosided" id="b29"><ref id="b30"/></bsdf>
<bsdf type="twosided" id="b30"><ref id="b31"/></bsdf>
<bsdf type="twosided" id="b31"><ref id="b32"/></bsdf>
<bsdf type="twosided" id="b32"><ref id="b33"/></bsdf>
<bsdf type="twosided" id="b33"><ref id="b34"/></bsdf>
<bsdf type="twosided" id="b34"><ref id="b35"/></bsdf>
<bsdf type="twosided" id="b35"><ref id="b36"/></bsdf>
<bsdf type="twosided" id="b36"><ref id="b37"/></bsdf>
<bsdf type="twosided" id="b37"><ref id="b38"/></bsdf>
<bsdf type="twosided" id="b38"><ref id="b39"/></bsdf>
<bsdf type="twosided" id="b39"><ref id="b40"/></bsdf>
<bsdf type="diffuse" id="b40"/>
</scene>
