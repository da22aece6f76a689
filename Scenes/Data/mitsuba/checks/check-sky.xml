<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: path tracing to max_depth 3 under a sky the camera sees (blocks of sky have
     no noise, so they are compared at the reference's own precision), a ceiling light, a two-sided tinted mirror seen
     from its back, a one-sided mirror seen from its back (black), a floor of a spectrum reflectance and a ball of an
     rgb of one number. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0.2, 1.5, 3.4" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.2, 0.25, 0.3"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="3"/>
        </transform>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="0.4"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.4"/>
            <rotate x="1" angle="90"/>
            <translate y="2.0" z="0.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 5, 4"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.4"/>
            <rotate y="1" angle="160"/>
            <translate x="-0.6" y="0.45" z="-0.2"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="conductor">
                <string name="material" value="none"/>
                <rgb name="specular_reflectance" value="0.9, 0.8, 0.6"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.4" y="0.35"/>
            <rotate y="1" angle="200"/>
            <translate x="0.7" y="0.4" z="-0.1"/>
        </transform>
        <bsdf type="conductor">
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.1" y="0.3" z="0.7"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7"/>
        </bsdf>
    </shape>
</scene>
