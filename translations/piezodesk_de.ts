<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/report.cpp" line="57"/>
        <source>&lt;h1&gt;PiezoDesk session report&lt;/h1&gt;&lt;p&gt;Session &lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Written %2&lt;br&gt;Device: %3&lt;br&gt;%4 runs&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="61"/>
        <source>(no run reached a device)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="64"/>
        <source>&lt;h2&gt;Runs&lt;/h2&gt;&lt;table&gt;&lt;tr&gt;&lt;th&gt;run&lt;/th&gt;&lt;th&gt;kind&lt;/th&gt;&lt;th&gt;channel&lt;/th&gt;&lt;th&gt;status&lt;/th&gt;&lt;th&gt;started&lt;/th&gt;&lt;th&gt;result&lt;/th&gt;&lt;/tr&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="109"/>
        <source>PiezoDesk session report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report.cpp" line="115"/>
        <source>%1: the report could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="135"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="140"/>
        <source>plot size %1 x %2 mm: each side must be 10..2000 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/plot_tools.cpp" line="150"/>
        <source>%1 could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="57"/>
        <source>channel %1: %2 V is outside 0..150 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="63"/>
        <source>channel %1: DAC code %2 is outside 0..65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="69"/>
        <source>channel %1: slew %2 V/s is outside (0, 1e6]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="139"/>
        <source>overview of %1 channels: 1..%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="172"/>
        <source>channel %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="183"/>
        <source>channel %1: setpoint is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="215"/>
        <location filename="../core/device/controller.cpp" line="253"/>
        <source>channel %1: the increment must be &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="220"/>
        <location filename="../core/device/controller.cpp" line="260"/>
        <source>channel %1: at least one cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="286"/>
        <source>recorder decimation must be &gt;= 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/controller.cpp" line="302"/>
        <source>watchdog must be 0 (off) to 3600 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::device::DeviceClient</name>
    <message>
        <location filename="../core/device/device_client.cpp" line="60"/>
        <source>cannot connect to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="67"/>
        <source>%1 did not identify itself: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="72"/>
        <source>reconnected to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="97"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="114"/>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="136"/>
        <source>unexpected data from the controller ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="146"/>
        <source>malformed binary block</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="161"/>
        <source>%1: the controller gave no verdict (not authenticated?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="172"/>
        <source>controller event: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="176"/>
        <source>%1 refused: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="182"/>
        <source>%1: unexpected verdict &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="192"/>
        <source>no answer to &apos;%1&apos; within %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/device_client.cpp" line="207"/>
        <source>link to %1 lost: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::device::RecorderStream</name>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="68"/>
        <source>cannot start the recorder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="72"/>
        <source>cannot read the servo rate: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="82"/>
        <source>cannot read channel %1&apos;s calibration: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="109"/>
        <source>recorder read of channel %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/device/recorder_stream.cpp" line="113"/>
        <source>malformed recorder block from channel %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment</name>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="94"/>
        <source>Initialization</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="95"/>
        <source>0 V, read the displacement every 50 ms 100 times and average: the zero position (paper, section II).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="101"/>
        <source>Steady-state sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="102"/>
        <source>A staircase over the voltage range run by the device, each level averaged: the static curve of eq. (2) and the hysteresis loop of Fig. 5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="115"/>
        <source>Step test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="116"/>
        <source>A voltage step run by the device, recorded every 10 ms until the response settles: the data TABLE I is identified from (paper, section III).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="122"/>
        <source>Open-loop verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="123"/>
        <source>Each target displacement is turned into a voltage by the inverse of the static curve (eq. (7)), applied, and compared with what the stack reaches (eqs. (8)-(9)).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="126"/>
        <source>Targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="128"/>
        <source>Target outputs in sensor counts, comma separated (the paper&apos;s 17779 and 57220).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="146"/>
        <source>Closed-loop test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="147"/>
        <source>The PID runs on the device against a reference; the measured response is compared with the simulation of the identified model (section IV-C, Fig. 6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="178"/>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="180"/>
        <source>A model file from piezoctl identify --format json (its recommended model); empty: eq. (1) at eq. (2)&apos;s gain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="193"/>
        <source>Identification run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="194"/>
        <source>Initialization, then a step test, then TABLE I and the recommended model (paper, section III).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="299"/>
        <source>model: cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="305"/>
        <source>model: %1 is not JSON: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="311"/>
        <source>model: %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="315"/>
        <source>model: %1 recommends no model (none is stable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="392"/>
        <source>sweep-run: there is no run %1 in the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="397"/>
        <source>sweep-run: run %1 is not a completed sweep with a fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="410"/>
        <source>unknown experiment &apos;%1&apos; (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::ClosedLoopExperiment</name>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="109"/>
        <source>the reference spans %1..%2 nm, beyond the stroke 0..%3 nm (0..150 V at %4 counts per code, %5 nm per count)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="127"/>
        <source>PID gains refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="130"/>
        <source>reference must be step, triangle or sine, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="132"/>
        <source>sample period must be 0.001..10 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="135"/>
        <source>pre-step time must be 0..1e4 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="137"/>
        <source>duration must be 10 samples to 1e5 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="139"/>
        <source>setpoint must be a number of nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="141"/>
        <source>the step must be a non-zero number of nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="144"/>
        <source>amplitude must be &gt; 0 nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="146"/>
        <source>period must be 10 samples to 1e5 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="148"/>
        <source>cycles must be 1..1000, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="150"/>
        <source>offset must be a number of nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="153"/>
        <source>the prediction model (%1) is not a stable transfer function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="156"/>
        <source>the prediction model&apos;s DC gain must be &gt; 0 counts per code, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="159"/>
        <source>the nominal calibration must be &gt; 0 nm per count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="174"/>
        <source>reading the channel&apos;s position and calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="202"/>
        <source>starting the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="216"/>
        <source>setting the PID gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="217"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="220"/>
        <source>closing the loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="232"/>
        <source>the device opened the loop at t = %1 s (emergency stop or watchdog)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="240"/>
        <source>closed loop: %1 s of %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="256"/>
        <source>only %1 records arrived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="319"/>
        <source>the prediction failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/closed_loop.cpp" line="399"/>
        <source>the PID trial is not stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Experiment</name>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="40"/>
        <source>lost the link to %1 during the run (the device ramps its outputs to 0 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="60"/>
        <source>channel must be 1..%1, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="81"/>
        <source>not connected to a device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="95"/>
        <source>the run is not stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="120"/>
        <source>taking control of the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="121"/>
        <source>bringing channel %1 to 0 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="122"/>
        <source>reading the servo rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="134"/>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="144"/>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="155"/>
        <source>recorder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="157"/>
        <source>the device lost %1 records (the host read too slowly)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/experiment.cpp" line="230"/>
        <source>making channel %1 safe failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::IdentifyExperiment</name>
    <message>
        <location filename="../core/experiment/identify.cpp" line="76"/>
        <source>identification: fitting %1 structures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/identify.cpp" line="100"/>
        <source>identification: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::InitExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="32"/>
        <source>samples must be 2..100000, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="34"/>
        <source>period must be 0.001..60 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="36"/>
        <source>drift warning threshold must be &gt;= 0 nm, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="47"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="48"/>
        <source>reading the device time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="54"/>
        <source>initialization: %1/%2 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="84"/>
        <source>drift of %1 nm over %2 s exceeds %3 nm: the stack was not at rest</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::Reader</name>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="214"/>
        <source>&apos;%1&apos; is not a parameter of %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="233"/>
        <source>%1 must be a number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="251"/>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/catalog.cpp" line="263"/>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::StepExperiment</name>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="110"/>
        <source>%1 must be 0..150 V, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="112"/>
        <source>the step from %1 V to %2 V is smaller than one DAC code (2.29 mV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="115"/>
        <source>sample period must be 0.001..10 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="117"/>
        <source>pre-step time must be 0..1000 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="119"/>
        <source>max-duration must be more than the pre-step time (%1 s) and at most 1e5 s, not %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="124"/>
        <source>settling window must be at least one sample</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="126"/>
        <source>settling hold must be &gt;= 0 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="128"/>
        <source>settling band must be in (0, 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="140"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="143"/>
        <source>starting the step sequence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="161"/>
        <source>step test: %1 s of at most %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/init_step.cpp" line="166"/>
        <source>no steady state within %1 s; the record ends there</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::SweepExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="56"/>
        <source>from must be 0..150 V, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="58"/>
        <source>to must be 0..150 V, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="60"/>
        <source>to (%1 V) must be above from (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="63"/>
        <source>increment must be at least one DAC code (0.0023 V), not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="66"/>
        <source>increment (%1 V) must not exceed the range (%2 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="69"/>
        <source>dwell must be more than 0 and at most 1e4 s, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="71"/>
        <source>averaging fraction must be in (0, 1], not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="74"/>
        <source>direction must be up, down or updown, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="76"/>
        <source>fit degree must be 1..5, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="93"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="97"/>
        <source>starting the staircase</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="113"/>
        <source>reading the staircase&apos;s state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="114"/>
        <source>sweep: %1 levels of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="118"/>
        <source>the staircase was aborted on the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="176"/>
        <source>only %1 levels were recorded, too few for the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="185"/>
        <source>steady-state fit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="211"/>
        <source>%1 levels recorded of %2 expected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::experiment::VerifyExperiment</name>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="231"/>
        <source>at least one target is needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="233"/>
        <source>the static slope must be &gt; 0 counts per code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="235"/>
        <source>the static intercept must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="237"/>
        <source>settle must be 0..1e4 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="239"/>
        <source>average must be in (0, 1e4] s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="241"/>
        <source>the output range must be &gt; 0 counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="244"/>
        <source>the static map cannot be inverted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="247"/>
        <source>target %1 counts is outside the reachable range %2..%3 counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="270"/>
        <source>configuring the recorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="271"/>
        <source>reading the device time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="286"/>
        <source>applying DAC code %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/experiment/sweep_verify.cpp" line="302"/>
        <source>verification: target %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::session::AppSession</name>
    <message>
        <location filename="../core/session/app_session.cpp" line="57"/>
        <source>connecting to %1</source>
        <translation type="unfinished">verbinde mit %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="80"/>
        <source>link to %1 lost: reconnecting (the device&apos;s watchdog ramps its outputs to 0 V)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="84"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="86"/>
        <source>connected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="107"/>
        <source>read-only: another host holds control of the controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="115"/>
        <source>not connected: %1 V not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="117"/>
        <source>channel %1 is running an experiment: cancel it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="122"/>
        <source>channel %1 set to %2 V</source>
        <translation type="unfinished">Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="124"/>
        <source>channel %1: %2 V refused: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="132"/>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation type="unfinished">NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="133"/>
        <source>emergency stop failed: %1</source>
        <translation type="unfinished">Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="213"/>
        <source>channel %1: the recorder lost %2 records (a gap in the trace)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="234"/>
        <source>channel %1: the controller restarted (its clock went back from %2 s to %3 s); the trace starts again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="285"/>
        <source>run %1 was interrupted (the program or the machine stopped during it); its data up to then is kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="289"/>
        <source>session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="297"/>
        <source>an experiment is running: the session cannot change now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="340"/>
        <source>not connected: the %1 was not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="342"/>
        <source>channel %1 is already running a %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="362"/>
        <source>%1 on channel %2 started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="380"/>
        <source>%1 on channel %2 (run %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="382"/>
        <source>%1 completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="384"/>
        <source>%1 cancelled: the channel is at 0 V in open loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="386"/>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/session/app_session.cpp" line="388"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ChannelOverview</name>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Ch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="21"/>
        <source>Seq</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="33"/>
        <source>Channel %1: manipulator %2, axis %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="73"/>
        <source>closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="73"/>
        <source>open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="79"/>
        <source>a sequence or an experiment is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/channel_overview.cpp" line="79"/>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ExperimentPage</name>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="52"/>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="72"/>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="74"/>
        <source>Run the experiment on the selected channel (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="76"/>
        <source>Cancel</source>
        <translation type="unfinished">Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="78"/>
        <source>Stop the run; the channel goes to 0 V in open loop and the data so far is kept</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="79"/>
        <source>Run again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="81"/>
        <source>Run once more with the parameters of the last run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="82"/>
        <source>Defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="83"/>
        <source>The paper&apos;s values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="95"/>
        <source>Idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="104"/>
        <source>Live data of this run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="108"/>
        <source>device time [s]</source>
        <translation type="unfinished">Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="108"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="108"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="108"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="110"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="111"/>
        <source>displacement</source>
        <translation type="unfinished">Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="113"/>
        <source>output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="119"/>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="158"/>
        <source>Start a run to see its result here; stored runs are on the Session page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="166"/>
        <source>Channel &lt;b&gt;%1 (%2)&lt;/b&gt; — choose another in the channel overview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="183"/>
        <source>Inverse: the line of slope and intercept given here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="185"/>
        <source>Inverse: the fit of sweep run %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="188"/>
        <source>Inverse: the fit of %1, the session&apos;s last sweep of this channel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="189"/>
        <source>Inverse: eq. (2) (no completed sweep of this channel in the session).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="198"/>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="199"/>
        <source>This channel is running an experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="201"/>
        <source>Run on channel %1 (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="217"/>
        <source>Running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="220"/>
        <source>Not started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="226"/>
        <source>Running on channel %1 (run %2)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="231"/>
        <source>%1 — ETA %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="258"/>
        <source>Completed: run %1 on channel %2, stored in the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="262"/>
        <source>Cancelled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="262"/>
        <source>&lt;b&gt;Failed:&lt;/b&gt; %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="263"/>
        <source> — the channel is left at 0 V in open loop; what was measured is kept in run %1 (%2 samples). &quot;Run again&quot; repeats it with the same parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="267"/>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/experiment_page.cpp" line="267"/>
        <source>The run failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::LivePlot</name>
    <message>
        <source>device time [s]</source>
        <translation type="vanished">Gerätezeit [s]</translation>
    </message>
    <message>
        <source>displacement [nm]</source>
        <translation type="vanished">Auslenkung [nm]</translation>
    </message>
    <message>
        <source>output [V]</source>
        <translation type="vanished">Ausgang [V]</translation>
    </message>
    <message>
        <source>displacement</source>
        <translation type="vanished">Auslenkung</translation>
    </message>
    <message>
        <source>output voltage</source>
        <translation type="vanished">Ausgangsspannung</translation>
    </message>
</context>
<context>
    <name>piezo::ui::LiveView</name>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="35"/>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="38"/>
        <source>Freeze the view; the data keep arriving (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="41"/>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="50"/>
        <source>Left axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="53"/>
        <location filename="../ui/plots/live_view.cpp" line="69"/>
        <location filename="../ui/plots/live_view.cpp" line="140"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="54"/>
        <location filename="../ui/plots/live_view.cpp" line="140"/>
        <source>sensor [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="69"/>
        <source>device time [s]</source>
        <translation type="unfinished">Gerätezeit [s]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="70"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="70"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="73"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="123"/>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="156"/>
        <source>%1 displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="159"/>
        <source>%1 output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="186"/>
        <source>Channel %1 (%2)</source>
        <translation type="unfinished">Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="236"/>
        <source>%1 counts   %2 V   t = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots/live_view.cpp" line="236"/>
        <source>%1 nm   %2 V   t = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>PiezoDesk</source>
        <translation>PiezoDesk</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="109"/>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="78"/>
        <source>run %1 %2 %3% %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="82"/>
        <source>ETA %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="112"/>
        <source> Controller </source>
        <translation> Steuerung </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="115"/>
        <source>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] or serial:/dev/ttyUSB0[?baud=115200]</source>
        <translation>sim[?profile=paper&amp;speed=10&amp;seed=1], tcp://HOST[:PORT] oder serial:/dev/ttyUSB0[?baud=115200]</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="118"/>
        <location filename="../ui/main_window.cpp" line="438"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="146"/>
        <source>The operator&apos;s day, in order; any step can be opened at any time (Ctrl+1 … Ctrl+8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="174"/>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="198"/>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="209"/>
        <source>Live view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="224"/>
        <source>STOP  (all to 0 V)</source>
        <translation>STOPP  (alle auf 0 V)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="226"/>
        <source>Emergency stop: every channel to open loop and 0 V at its slew limit (Esc)</source>
        <translation>Not-Aus: jeder Kanal in den offenen Regelkreis und mit seiner Anstiegsgrenze auf 0 V (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="291"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="292"/>
        <source>&amp;New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="297"/>
        <source>&amp;Open session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="298"/>
        <source>Open session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="300"/>
        <source>Sessions (*.sqlite *.db);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="304"/>
        <source>&amp;Recent sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="306"/>
        <source>Export selected &amp;run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="309"/>
        <source>Select a run on the Session page first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="311"/>
        <source>Export &amp;session…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="312"/>
        <source>Export &amp;plot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Session &amp;report (PDF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="315"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="317"/>
        <source>&amp;Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="318"/>
        <source>&amp;Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="319"/>
        <source>&amp;Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="321"/>
        <source>Emergency &amp;stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="323"/>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="326"/>
        <source>Start %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="332"/>
        <source>Cancel every run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="342"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="343"/>
        <source>&amp;About PiezoDesk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="344"/>
        <source>PiezoDesk %1 — operator application for nanoscale piezo actuators; user guide: docs/user-guide.md</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>%1 — PiezoDesk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="479"/>
        <source>This page has no plot to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="482"/>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="483"/>
        <source>PNG (*.png);;SVG (*.svg);;PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="488"/>
        <source>plot written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="497"/>
        <source>Session report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="500"/>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="506"/>
        <source>report written to %1 (%2 pages)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="514"/>
        <source>Export the session into a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="520"/>
        <source>session exported: %1 files in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="529"/>
        <source>An experiment is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="530"/>
        <source>Closing the window cancels the running experiment; its channel goes to 0 V in open loop and the data measured so far is kept. Close anyway?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP: every output ramped to 0 V</source>
        <translation type="vanished">NOT-AUS: alle Ausgänge auf 0 V gefahren</translation>
    </message>
    <message>
        <source>emergency stop failed: %1</source>
        <translation type="vanished">Not-Aus fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="199"/>
        <location filename="../ui/main_window.cpp" line="237"/>
        <location filename="../ui/main_window.cpp" line="275"/>
        <source>Output</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="249"/>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="251"/>
        <source>0-150 V; the DAC resolves 2.29 mV</source>
        <translation>0-150 V; der DAC löst 2,29 mV auf</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="252"/>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="254"/>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="256"/>
        <source>0 V</source>
        <translation>0 V</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="164"/>
        <location filename="../ui/main_window.cpp" line="261"/>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="274"/>
        <source>Displacement</source>
        <translation>Auslenkung</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="276"/>
        <source>Device time</source>
        <translation>Gerätezeit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="206"/>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <source>Channel 1 (%1)</source>
        <translation type="vanished">Kanal 1 (%1)</translation>
    </message>
    <message>
        <source>Channel %1 (%2)</source>
        <translation type="vanished">Kanal %1 (%2)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="216"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>connecting to %1</source>
        <translation type="vanished">verbinde mit %1</translation>
    </message>
    <message>
        <source>channel %1 set to %2 V</source>
        <translation type="vanished">Kanal %1 auf %2 V gesetzt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="437"/>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="442"/>
        <source>Connecting…</source>
        <translation>Verbinde…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="443"/>
        <location filename="../ui/main_window.cpp" line="448"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="447"/>
        <source>Link lost: reconnecting…</source>
        <translation>Verbindung verloren: verbinde neu…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="453"/>
        <source>Connected: %1</source>
        <translation>Verbunden: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="455"/>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="60"/>
        <source>Control: this window</source>
        <translation>Steuerung: dieses Fenster</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="60"/>
        <source>Read-only: another host holds control</source>
        <translation>Nur lesen: ein anderer Rechner hat die Steuerung</translation>
    </message>
    <message>
        <source>channel %1: %2 records lost by the recorder (gap in the plot)</source>
        <translation type="vanished">Kanal %1: %2 Datensätze vom Rekorder verloren (Lücke im Plot)</translation>
    </message>
</context>
<context>
    <name>piezo::ui::ParameterForm</name>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="33"/>
        <source>
Range %1 .. %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="35"/>
        <source>
Default %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="44"/>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="57"/>
        <source>Choose a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="60"/>
        <source>Model file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/widgets/parameter_form.cpp" line="61"/>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::ResultView</name>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="168"/>
        <source>No result yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="200"/>
        <source>Warnings: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="208"/>
        <source>&lt;b&gt;Zero position %1&lt;/b&gt; (%2 counts), std %3, drift %4 (%5 over the run)%6 — %7 samples in %8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="210"/>
        <location filename="../ui/pages/result_view.cpp" line="212"/>
        <location filename="../ui/pages/result_view.cpp" line="214"/>
        <location filename="../ui/pages/result_view.cpp" line="220"/>
        <location filename="../ui/pages/result_view.cpp" line="399"/>
        <source>nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="213"/>
        <source>nm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="216"/>
        <source> &lt;span style=&apos;color:#b06000&apos;&gt;drift warning&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="219"/>
        <location filename="../ui/pages/result_view.cpp" line="220"/>
        <location filename="../ui/pages/result_view.cpp" line="299"/>
        <location filename="../ui/pages/result_view.cpp" line="302"/>
        <location filename="../ui/pages/result_view.cpp" line="303"/>
        <location filename="../ui/pages/result_view.cpp" line="322"/>
        <location filename="../ui/pages/result_view.cpp" line="385"/>
        <location filename="../ui/pages/result_view.cpp" line="399"/>
        <location filename="../ui/pages/result_view.cpp" line="411"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="220"/>
        <location filename="../ui/pages/result_view.cpp" line="303"/>
        <location filename="../ui/pages/result_view.cpp" line="322"/>
        <location filename="../ui/pages/result_view.cpp" line="399"/>
        <location filename="../ui/pages/result_view.cpp" line="411"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>time from the start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="220"/>
        <location filename="../ui/pages/result_view.cpp" line="399"/>
        <source>displacement [nm]</source>
        <translation type="unfinished">Auslenkung [nm]</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="226"/>
        <source>readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="235"/>
        <source>&lt;b&gt;y = %1&lt;/b&gt; (counts against DAC code u, eq. (2)), R² %2, RMSE %3 counts; hysteresis &lt;b&gt;%4% of range&lt;/b&gt;; %5 levels of %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="258"/>
        <location filename="../ui/pages/result_view.cpp" line="278"/>
        <location filename="../ui/pages/result_view.cpp" line="322"/>
        <location filename="../ui/pages/result_view.cpp" line="411"/>
        <source>output [V]</source>
        <translation type="unfinished">Ausgang [V]</translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="258"/>
        <location filename="../ui/pages/result_view.cpp" line="303"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>sensor [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="258"/>
        <location filename="../ui/pages/result_view.cpp" line="278"/>
        <location filename="../ui/pages/result_view.cpp" line="322"/>
        <location filename="../ui/pages/result_view.cpp" line="411"/>
        <source>V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="258"/>
        <location filename="../ui/pages/result_view.cpp" line="278"/>
        <location filename="../ui/pages/result_view.cpp" line="303"/>
        <location filename="../ui/pages/result_view.cpp" line="346"/>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <location filename="../ui/pages/result_view.cpp" line="386"/>
        <location filename="../ui/pages/result_view.cpp" line="430"/>
        <source>counts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="265"/>
        <location filename="../ui/pages/result_view.cpp" line="266"/>
        <location filename="../ui/pages/result_view.cpp" line="279"/>
        <source>ascending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="267"/>
        <location filename="../ui/pages/result_view.cpp" line="268"/>
        <location filename="../ui/pages/result_view.cpp" line="280"/>
        <source>descending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="276"/>
        <source>fit (eq. 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="278"/>
        <source>residual [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="291"/>
        <source>Step %1 → %2 DAC codes: %3 → %4 counts, static gain &lt;b&gt;%5 counts/code&lt;/b&gt;; settling (%6% band) &lt;b&gt;%7&lt;/b&gt;%8; %9 samples at %10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="300"/>
        <source> (not settled before the end of the record)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="312"/>
        <source>response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="317"/>
        <source>step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="319"/>
        <source>settled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="323"/>
        <location filename="../ui/pages/result_view.cpp" line="417"/>
        <source>output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="327"/>
        <source>Worst error &lt;b&gt;%1% of range&lt;/b&gt; (eqs. (8)-(9)) over %2 targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="343"/>
        <location filename="../ui/pages/result_view.cpp" line="346"/>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <source>target [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="343"/>
        <source>input [code]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="343"/>
        <source>measured [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="344"/>
        <source>error [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="344"/>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <source>error [% of range]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="346"/>
        <source>output [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="347"/>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="348"/>
        <location filename="../ui/pages/result_view.cpp" line="383"/>
        <location filename="../ui/pages/result_view.cpp" line="394"/>
        <location filename="../ui/pages/result_view.cpp" line="409"/>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="349"/>
        <source>%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="350"/>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="361"/>
        <source>PID Kp %1, Ki %2, Kd %3, N %4 on the device; prediction off by &lt;b&gt;%5 nm RMS&lt;/b&gt; (max %6 nm); model: %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="383"/>
        <source>figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="383"/>
        <location filename="../ui/pages/result_view.cpp" line="395"/>
        <source>predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="385"/>
        <source>time from the reference start [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="385"/>
        <source>position about rest [counts]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="393"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="408"/>
        <source>setpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="428"/>
        <source>The stored table cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/result_view.cpp" line="436"/>
        <source>recorded</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::RunsModel</name>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="46"/>
        <source>partial: %1 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="48"/>
        <source>zero %1 nm, std %2 nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="50"/>
        <source>slope %1, hysteresis %2%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="54"/>
        <source>gain %1 counts/code, settling %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="56"/>
        <source>worst error %1% of range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="60"/>
        <source>settling %1 s (predicted %2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="63"/>
        <source>tracking RMS %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="69"/>
        <source>no stable model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="70"/>
        <source>recommends %1p%2z%3, fit %4%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="113"/>
        <source> (crash)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="120"/>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="133"/>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="135"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="137"/>
        <source>Channel</source>
        <translation type="unfinished">Kanal</translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="139"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="141"/>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="143"/>
        <source>Duration (wall)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/models/runs_model.cpp" line="145"/>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>piezo::ui::SessionPage</name>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="38"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="40"/>
        <location filename="../ui/pages/session_page.cpp" line="46"/>
        <source>all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="44"/>
        <source>Channel</source>
        <translation type="unfinished">Kanal</translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="51"/>
        <source>Use for Verify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="52"/>
        <source>Invert this sweep&apos;s fit on the Verify page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="53"/>
        <source>Export run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="54"/>
        <source>The run&apos;s samples as CSV (with a .meta.json sidecar) and the run as JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="104"/>
        <source>Export run %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="106"/>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="111"/>
        <source>exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="120"/>
        <source>Session &lt;b&gt;%1&lt;/b&gt; — %2 runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="123"/>
        <source>No session open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="153"/>
        <source>Select a run to see it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="156"/>
        <source>run %1: %2, %3
started %4
device %5
software %6
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="161"/>
        <source>message: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="163"/>
        <source>INTERRUPTED: the program or the machine stopped during this run; its data up to then is kept.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="164"/>
        <source>
parameters
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="170"/>
        <source>No result stored (%1); %2 samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/pages/session_page.cpp" line="179"/>
        <source>no session is open</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
