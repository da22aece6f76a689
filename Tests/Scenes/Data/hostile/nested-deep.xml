<!-- expect: nest deeper than 64 -->
<scene version="3.0.0">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="twosided">
<bsdf type="diffuse"/>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</bsdf>
</scene>
