<?xml version="1.0" encoding="utf-8"?>
<!-- A check of the loader against Mitsuba: path tracing at unlimited depth with hide_emitters (camera rays pass
     through the lights and see black sky), a field of view from a focal length, a box filter, a sky and two lights,
     a glass cube of relative index bk7 / water, a copper-tinted mirror sphere and a sphere given by to_world. -->
<scene version="3.0.0">
    <integrator type="path">
        <boolean name="hide_emitters" value="true"/>
    </integrator>

    <sensor type="perspective">
        <string name="focal_length" value="35mm"/>
        <transform name="to_world">
            <lookat origin="2.2, 1.5, 3.2" target="0, 0.4, 0"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="72"/>
            <integer name="height" value="56"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="64"/>
        </sampler>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.4, 0.5, 0.7"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1.5"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.5, 0.45, 0.4"/>
            </bsdf>
        </bsdf>
    </shape>

    <shape type="cube">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="0.6" y="0.8" angle="25"/>
            <translate x="-0.3" y="0.45" z="0.2"/>
        </transform>
        <bsdf type="dielectric">
            <string name="int_ior" value="bk7"/>
            <string name="ext_ior" value="water"/>
        </bsdf>
    </shape>

    <shape type="sphere">
        <transform name="to_world">
            <scale value="0.3"/>
            <translate x="0.6" y="0.3" z="-0.5"/>
        </transform>
        <bsdf type="conductor">
            <string name="material" value="none"/>
            <rgb name="specular_reflectance" value="0.95, 0.64, 0.54"/>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="0.3" y="0.15" z="0.9"/>
        <float name="radius" value="0.15"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.1, 0.6, 0.3"/>
        </bsdf>
    </shape>

    <!-- a sphere light in view, which the camera looks through -->
    <shape type="sphere">
        <point name="center" x="-0.9" y="0.9" z="-0.3"/>
        <float name="radius" value="0.15"/>
        <emitter type="area">
            <rgb name="radiance" value="12, 10, 8"/>
        </emitter>
    </shape>

    <!-- a rectangle light above, facing down -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate x="1" angle="90"/>
            <translate y="2.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5"/>
        </emitter>
    </shape>
</scene>
