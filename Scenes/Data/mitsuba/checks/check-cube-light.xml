<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: direct light (Method 2) from a cube light, turned twice and scaled unequally
     along its axes, whose surface is also a tinted mirror; a leaning rectangle light with a two-sided bsdf (the light
     itself emits on its front only); a dim red sphere light; and a mirror sphere (conductor of material none, no tint)
     sized by its to_world. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="direct"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0.5, 1.8, 3.6" target="0, 0.5, 0" up="0, 1, 0"/>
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

    <!-- floor and back wall -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="3"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="2.5" z="-1.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.3, 0.5, 0.3"/>
        </bsdf>
    </shape>

    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.15" z="0.2"/>
            <rotate y="1" angle="30"/>
            <rotate x="1" angle="20"/>
            <translate x="-0.7" y="0.6" z="0.2"/>
        </transform>
        <bsdf type="conductor">
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.5, 0.7, 0.9"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="3, 2.5, 2"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.2"/>
            <rotate x="1" angle="70"/>
            <translate x="0.7" y="0.9" z="-0.4"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.7"/>
            </bsdf>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="2, 2.5, 4"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.4" z="0.6"/>
        <float name="radius" value="0.25"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.3, 0.3"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="0.5, 0.2, 0.2"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <transform name="to_world">
            <scale value="0.35"/>
            <translate x="0.1" y="0.35" z="0.7"/>
        </transform>
        <bsdf type="conductor">
            <string name="material" value="none"/>
        </bsdf>
    </shape>
</scene>
