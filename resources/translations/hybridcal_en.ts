<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>hc::ui::CalibrationReport</name>
    <message numerus="yes">
        <source>%1: %n combinations of parameters cannot be identified (rank %2 of %3):</source>
        <translation>
            <numerusform>%1: %n combination of parameters cannot be identified (rank %2 of %3):</numerusform>
            <numerusform>%1: %n combinations of parameters cannot be identified (rank %2 of %3):</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::ForeignTraceDialog</name>
    <message numerus="yes">
        <source>The first %n row(s) parse.</source>
        <translation>
            <numerusform>The first %n row parses.</numerusform>
            <numerusform>The first %n rows parse.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::ManualLengthsPanel</name>
    <message numerus="yes">
        <source>%n pose(s) taken.</source>
        <translation>
            <numerusform>%n pose taken.</numerusform>
            <numerusform>%n poses taken.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n length(s) pasted.</source>
        <translation>
            <numerusform>%n length pasted.</numerusform>
            <numerusform>%n lengths pasted.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::PolarDeviationPlot</name>
    <message numerus="yes">
        <source>%n samples beyond the ±%1 µm scale (up to %2 µm), drawn at the rim as ×: choose a larger scale</source>
        <translation>
            <numerusform>%n sample beyond the ±%1 µm scale (up to %2 µm), drawn at the rim as ×: choose a larger scale</numerusform>
            <numerusform>%n samples beyond the ±%1 µm scale (up to %2 µm), drawn at the rim as ×: choose a larger scale</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::ProfilesPage</name>
    <message numerus="yes">
        <source>%n sessions</source>
        <translation>
            <numerusform>%n session</numerusform>
            <numerusform>%n sessions</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n calibrations</source>
        <translation>
            <numerusform>%n calibration</numerusform>
            <numerusform>%n calibrations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n circular tests</source>
        <translation>
            <numerusform>%n circular test</numerusform>
            <numerusform>%n circular tests</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::RecordingsPanel</name>
    <message numerus="yes">
        <source>%n dwell(s) found</source>
        <translation>
            <numerusform>%n dwell found</numerusform>
            <numerusform>%n dwells found</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n measurement(s)</source>
        <translation>
            <numerusform>%n measurement</numerusform>
            <numerusform>%n measurements</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n excluded by you</source>
        <translation>
            <numerusform>%n excluded by you</numerusform>
            <numerusform>%n excluded by you</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n left out</source>
        <translation>
            <numerusform>%n left out</numerusform>
            <numerusform>%n left out</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>It runs on %1 bars in this order: %2 mm, with %n bar change(s), two operator stops (M00) each; the time includes the changes&apos; rapids, not the stops.</source>
        <translation>
            <numerusform>It runs on %1 bars in this order: %2 mm, with %n bar change, two operator stops (M00) each; the time includes the changes&apos; rapids, not the stops.</numerusform>
            <numerusform>It runs on %1 bars in this order: %2 mm, with %n bar changes, two operator stops (M00) each; the time includes the changes&apos; rapids, not the stops.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>hc::ui::ReviewPage</name>
    <message numerus="yes">
        <source>&lt;p&gt;%n combinations cannot be identified from this data:&lt;/p&gt;&lt;ol&gt;</source>
        <translation>
            <numerusform>&lt;p&gt;%n combination cannot be identified from this data:&lt;/p&gt;&lt;ol&gt;</numerusform>
            <numerusform>&lt;p&gt;%n combinations cannot be identified from this data:&lt;/p&gt;&lt;ol&gt;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;p style=&apos;color:#b00020&apos;&gt;%n estimates are poorly determined (|estimate| &amp;lt; 2σ, or 1σ above the limit): %1. Add poses or measure with another centre to determine them.&lt;/p&gt;</source>
        <translation>
            <numerusform>&lt;p style=&apos;color:#b00020&apos;&gt;%n estimate is poorly determined (|estimate| &amp;lt; 2σ, or 1σ above the limit): %1. Add poses or measure with another centre to determine them.&lt;/p&gt;</numerusform>
            <numerusform>&lt;p style=&apos;color:#b00020&apos;&gt;%n estimates are poorly determined (|estimate| &amp;lt; 2σ, or 1σ above the limit): %1. Add poses or measure with another centre to determine them.&lt;/p&gt;</numerusform>
        </translation>
    </message>
</context>
</TS>
