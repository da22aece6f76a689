<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: path tracing to max_depth 6 in a room open towards the camera and the sky
     outside, lit by a ceiling light: a floor of rough metal (roughconductor, ggx, alpha 0.1, tinted) that blurs the
     walls, the balls and the light in it; a rough copper ball (ggx, alpha 0.4) that reflects the floor, the walls and
     the sky beyond the open side; a diffuse ball seen in both; coloured diffuse walls; a tent filter. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1, 3.2" target="0, 0.8, 0" up="0, 1, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="80"/>
            <integer name="height" value="64"/>
            <rfilter type="tent"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.35, 0.45"/>
    </emitter>

    <!-- the room, 2 x 2 x 2.2, open at the front (+z): a glossy floor, a ceiling, back, left and right walls -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="1.1"/>
            <rotate x="1" angle="-90"/>
            <translate z="0.1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.1"/>
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.75, 0.75, 0.7"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="1.1"/>
            <rotate x="1" angle="90"/>
            <translate y="2" z="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <translate y="1" z="-1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.1" y="1"/>
            <rotate y="1" angle="90"/>
            <translate x="-1" y="1" z="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.65, 0.2, 0.15"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.1" y="1"/>
            <rotate y="1" angle="-90"/>
            <translate x="1" y="1" z="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.5, 0.25"/>
        </bsdf>
    </shape>

    <!-- a ceiling light facing down -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="1" angle="90"/>
            <translate y="1.99" z="-0.1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="10, 9, 8"/>
        </emitter>
    </shape>

    <!-- a rough copper ball and a diffuse ball, standing on the glossy floor -->
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.4" z="-0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.4"/>
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.95, 0.64, 0.54"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.45" y="0.3" z="0.25"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.35, 0.8"/>
        </bsdf>
    </shape>
</scene>
