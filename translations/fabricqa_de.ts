<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>DatabaseCheck</name>
    <message>
        <source>Results database is read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1.

FabricQA opens it read-only: captures are disabled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Results database cannot be used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1

Start a new, empty database? The old file is renamed, not deleted or overwritten, so it can still be examined or recovered.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a new database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New results database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The old database was renamed to
%1
A new one is created at
%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ModelSummary</name>
    <message>
        <source>no fit statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R² %1, LOO error %2 grades</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CV accuracy %1, within half a grade %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model file has no fit statistics.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rated specimens: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R² (combined, training set): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R² %1 alone: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit RMSE: %1 grades</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave-one-out RMSE: %1 grades (largest error %2 grades)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimens: %1, predictions: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-validated accuracy: %1 (SD over repeats %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Within half a grade: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Within one grade: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean absolute error: %1 grades</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Confusion table (rows: visual grade, columns: predicted grade), summed over repeats:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per grade (Table 5.2 layout):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Misclassified:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Options</name>
    <message>
        <source>worker threads for analysis jobs (default: cores - 1)</source>
        <translation>Worker-Threads für Analyseaufträge (Standard: Kerne − 1)</translation>
    </message>
    <message>
        <source>worker threads reserved for camera jobs (one per camera)</source>
        <translation>Für Kameraaufträge reservierte Worker-Threads (einer pro Kamera)</translation>
    </message>
    <message>
        <source>finished jobs kept in the history</source>
        <translation>Im Verlauf aufbewahrte abgeschlossene Aufträge</translation>
    </message>
    <message>
        <source>shortest interval between progress updates of one job, in ms</source>
        <translation>Kürzester Abstand zwischen Fortschrittsmeldungen eines Auftrags, in ms</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>cannot read %1</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
</context>
<context>
    <name>SelfTest</name>
    <message>
        <source>Self-test</source>
        <translation>Selbsttest</translation>
    </message>
    <message>
        <source>Resources folder</source>
        <translation>Ressourcenordner</translation>
    </message>
    <message>
        <source>Data folder write/read</source>
        <translation>Datenordner schreiben/lesen</translation>
    </message>
    <message>
        <source>Image codec round trip</source>
        <translation>Bildcodec-Rundlauf</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::AboutDialog</name>
    <message>
        <source>About FabricQA</source>
        <translation>Über FabricQA</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>A workstation for textile QA labs: it reconstructs a fabric specimen&apos;s surface in 3D from a calibrated stereo pair of cameras and grades wrinkling and pilling from it.</source>
        <translation>Ein Arbeitsplatz für Textilprüflabore: Er rekonstruiert die Oberfläche einer Stoffprobe dreidimensional mit einem kalibrierten Stereokamerapaar und bewertet daraus Knitterung und Pilling.</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>&amp;Copy versions</source>
        <translation>Versionen &amp;kopieren</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibCapturePage</name>
    <message>
        <source>Show the whole target to both cameras.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold the target still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tilt the target more (up to about 40 degrees).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bring the target closer so that it fills more of the image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target farther away.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the left.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the right.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the top.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the bottom.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enough views: continue to compute the calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the target through the field of view, tilting it. A view is taken when the target is still and the view adds something; the green cells show where target points fell so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skew</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture automatically when the target is still and the view is new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated rig: move the target to its next scripted pose after each capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next simulated pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard all views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The capture failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated rig cannot hold this target: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live view cannot start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right camera: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left camera: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> - left: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, right: </source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n point(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> (dropped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was captured but the target was not found at full resolution; it will not be used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n usable view(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> - capturing...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibPreviewView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibReviewPage</name>
    <message>
        <source>Compute and review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a view&apos;s bars to leave it out (or take it back); the calibration is computed again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reprojection error per view (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing again...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Calibrated from %n view(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Rectified vertical error of the matched target points: %1 px RMS, %2 px max (the lines must run through the same features in both images).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (dropped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fx (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fy (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cx (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cy (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>p2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>k3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stereo RMS %1 px, baseline %2 mm, model %3.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibSavePage</name>
    <message>
        <source>Save and activate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved as %1 and made the active calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1. The calibration that was active stays active.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new calibration %1 is kept as a new version in %2. The active calibration now is %3; it stays active unless the new one is saved and reads back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibTargetPage</name>
    <message>
        <source>Calibration target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the target you will hold in front of both cameras and enter its dimensions. Print it at 100 % and check the printed ruler before use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Chessboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Symmetric circle grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Asymmetric circle grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Two-plane circle target (reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ChArUco board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0.7 x square</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Columns:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rows:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spacing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Circle diameter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fold offset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Marker side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dictionary:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print target...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This target cannot be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written %1. Print it at 100 % (no fit to page) and check the ruler.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The target could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibWizard</name>
    <message>
        <source>Calibrate the rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration: capture %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture and detect</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Calibration: compute (%n view(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraPreview</name>
    <message>
        <source>Clipping: %1 % white, %2 % black - adjust the exposure</source>
        <translation>Übersteuert: %1 % Weiß, %2 % Schwarz – Belichtung anpassen</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>DISCONNECTED</source>
        <translation>GETRENNT</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>%1 | %2 x %3 | %4 fps | sharpness %5</source>
        <translation>%1 | %2 x %3 | %4 fps | Schärfe %5</translation>
    </message>
    <message>
        <source> | live view off</source>
        <translation> | Live-Ansicht aus</translation>
    </message>
    <message>
        <source>Live view is off</source>
        <translation>Live-Ansicht ist aus</translation>
    </message>
    <message>
        <source>%1 camera: %2 (%3)</source>
        <translation>%1 Kamera: %2 (%3)</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Linke</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechte</translation>
    </message>
    <message>
        <source>SIMULATED</source>
        <translation>SIMULIERT</translation>
    </message>
    <message>
        <source>Camera busy: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> | in focus %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera stopped answering.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check the USB cable and that the camera is switched on and awake; it is reopened automatically, live view resumes by itself.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera cannot be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening is retried every second while live view is on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live view stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peaking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Focus peaking: tints the edges that are in focus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peaking threshold: edges stronger than this are tinted (lower shows more)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loupe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shows live-view pixels at 1:1 or 2:1; click or hover the point to inspect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished">Einstellungen</translation>
    </message>
    <message>
        <source>The camera&apos;s own settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thirds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fine grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Framing grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loupe magnification</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraSettingsPanel</name>
    <message>
        <source>Reading the camera&apos;s settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The settings cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Setting %1 to %2...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is now %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The camera did not take %1 = %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Aperture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shutter speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ISO</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>White balance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Focus mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown (not readable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not offered (the simulated rig renders one fixed exposure)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not offered by this camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read-only on this camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read settings from the camera</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CapturePanel</name>
    <message>
        <source>Specimen %1: capturing, then grading (see the Jobs dock). You can enter the next specimen now.</source>
        <translation>Probe %1: wird aufgenommen, danach bewertet (siehe Fenster „Aufträge“). Sie können jetzt die nächste Probe eingeben.</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>Probe</translation>
    </message>
    <message>
        <source>Specimen &amp;ID:</source>
        <translation>Proben-&amp;ID:</translation>
    </message>
    <message>
        <source>&amp;Lot:</source>
        <translation>&amp;Charge:</translation>
    </message>
    <message>
        <source>&amp;Fabric:</source>
        <translation>&amp;Stoff:</translation>
    </message>
    <message>
        <source>Fi&amp;bre content:</source>
        <translation>&amp;Faserzusammensetzung:</translation>
    </message>
    <message>
        <source>C&amp;onstruction:</source>
        <translation>&amp;Konstruktion:</translation>
    </message>
    <message>
        <source>Colo&amp;ur:</source>
        <translation>Fa&amp;rbe:</translation>
    </message>
    <message>
        <source>Test &amp;method:</source>
        <translation>Prüf&amp;methode:</translation>
    </message>
    <message>
        <source>&amp;Cycles (wash / abrasion):</source>
        <translation>&amp;Zyklen (Wäsche / Scheuern):</translation>
    </message>
    <message>
        <source>O&amp;perator:</source>
        <translation>&amp;Bediener:</translation>
    </message>
    <message>
        <source>scan or type, Enter starts</source>
        <translation>scannen oder eingeben, Eingabetaste startet</translation>
    </message>
    <message>
        <source>SIMULATED specimen (no camera attached)</source>
        <translation>SIMULIERTE Probe (keine Kamera angeschlossen)</translation>
    </message>
    <message>
        <source>The simulated rig renders this specimen; it is not a real measurement.</source>
        <translation>Diese Probe wird vom simulierten Messaufbau erzeugt; es handelt sich nicht um eine echte Messung.</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>Textur:</translation>
    </message>
    <message>
        <source>Wrinkle severity (0-1):</source>
        <translation>Knitterstärke (0-1):</translation>
    </message>
    <message>
        <source>Pilling grade (5-1):</source>
        <translation>Pillingnote (5-1):</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>Captures at %1 x %2 (scale %3; setting capture/simulated_scale).</source>
        <translation>Aufnahme mit %1 x %2 (Maßstab %3; Einstellung capture/simulated_scale).</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>Aufnehmen &amp;&amp; Bewerten</translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Start a test (its ID), then capture its %n specimen(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Test %1: specimen %2 of %3 next.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test %1 has all %2 specimens; start the next test.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test %1 started (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen %1 has no stored capture to re-grade.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen %1: re-grading its stored capture with the current model (the old result is kept).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-grade the stored capture of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a test first (Triplicate test: enter its ID, then Start test).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test %1 has all its specimens; start the next test.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen %1: %2 repetitions queued (study %3); the spread is shown when all are graded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen %1 (%2 of %3 of test %4): capturing, then grading.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Test ID:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Repetitions:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Single specimen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Triplicate test (3 specimens)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeatability study (same specimen N times)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. T-2026-001</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The specimen is placed on the table again before every repetition.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CaptureSession</name>
    <message>
        <source>Capture %1</source>
        <translation>Aufnahme %1</translation>
    </message>
    <message>
        <source>Grade %1</source>
        <translation>Bewertung %1</translation>
    </message>
    <message>
        <source>Enter or scan a specimen ID first.</source>
        <translation>Zuerst eine Proben-ID eingeben oder scannen.</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is being captured or graded right now; use a new ID.</source>
        <translation>Die Proben-ID „%1“ wird gerade aufgenommen oder bewertet; bitte eine neue ID verwenden.</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>Die Ergebnisdatenbank kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>Capture failed: %1</source>
        <translation>Aufnahme fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Grading failed: %1</source>
        <translation>Bewertung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Re-grade %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is already used in %2; every specimen needs its own ID. Scan or type a new ID, or re-grade the stored capture of &quot;%1&quot; with the current model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a test ID first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tests cannot be started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test ID &quot;%1&quot; is already used; give the new test its own ID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A repeatability study needs at least 2 repetitions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-grading is disabled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen &quot;%1&quot; is being graded right now; wait until it is done.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prepare re-grade %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ExportDialog</name>
    <message>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished">Von</translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished">bis</translation>
    </message>
    <message>
        <source>any</source>
        <translation type="unfinished">alle</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished">Durchsuchen …</translation>
    </message>
    <message>
        <source>Date range:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation type="unfinished">Charge:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation type="unfinished">Methode:</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File name (.pdf and .csv):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a folder and a file name first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The date range ends before it starts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting %1 (see the Jobs dock)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) exported to %1 and %2</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The export was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::HistoryPanel</name>
    <message>
        <source>No results yet: %1 does not exist.</source>
        <translation>Noch keine Ergebnisse: %1 existiert nicht.</translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation> (überschrieben)</translation>
    </message>
    <message numerus="yes">
        <source>%n result(s) in %1</source>
        <translation>
            <numerusform>%n Ergebnis in %1</numerusform>
            <numerusform>%n Ergebnisse in %1</numerusform>
        </translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>Charge:</translation>
    </message>
    <message>
        <source>Specimen:</source>
        <translation>Probe:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Methode:</translation>
    </message>
    <message>
        <source>any</source>
        <translation>alle</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Captured (UTC)</source>
        <translation>Aufgenommen (UTC)</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>Probe</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>Charge</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>Glätte</translation>
    </message>
    <message>
        <source>Pilling</source>
        <translation>Pilling</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Re-grade with current model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grades the selected capture again; its earlier result is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeatability study...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One PDF summary report and a CSV of the date range, lot and method chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test / study</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobTableModel</name>
    <message>
        <source>Queued</source>
        <translation>Wartend</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1/%2 %3</source>
        <translation>%1/%2 %3</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>Auftrag</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>Aufträge</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>Abgeschlossene entfernen</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LivePreview</name>
    <message>
        <source>Stop live view</source>
        <translation>Live-Ansicht beenden</translation>
    </message>
    <message>
        <source>Start live view</source>
        <translation>Live-Ansicht starten</translation>
    </message>
    <message>
        <source>Copying the left camera&apos;s settings to the right camera...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The settings were not copied: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neither camera offers settings that can be copied.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n setting(s) copied to the right camera</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>; not copied:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; both cameras now have the same settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same settings on both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copies the left camera&apos;s settings to the right camera where both offer them</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LogDock</name>
    <message numerus="yes">
        <source>%n log line(s) not shown here (too many at once); the log file has them</source>
        <translation>
            <numerusform>%n Protokollzeile hier nicht angezeigt (zu viele auf einmal); sie steht in der Protokolldatei</numerusform>
            <numerusform>%n Protokollzeilen hier nicht angezeigt (zu viele auf einmal); sie stehen in der Protokolldatei</numerusform>
        </translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>&amp;Anzeigen:</translation>
    </message>
    <message>
        <source>Debug and above</source>
        <translation>Debug und höher</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>Info und höher</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Warnungen und Fehler</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Nur Fehler</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::MainWindow</name>
    <message>
        <source>%1 finished in %2</source>
        <translation>%1 abgeschlossen in %2</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>FabricQA</source>
        <translation>FabricQA</translation>
    </message>
    <message>
        <source>FabricQA - %1</source>
        <translation>FabricQA – %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open Data Folder</source>
        <translation>Datenordner ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Show the folder where sessions and results are kept</source>
        <translation>Den Ordner anzeigen, in dem Sitzungen und Ergebnisse liegen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation>Werkzeugleiste</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>E&amp;xtras</translation>
    </message>
    <message>
        <source>&amp;Self-test</source>
        <translation>&amp;Selbsttest</translation>
    </message>
    <message>
        <source>Check the resources folder, the data folder and the image codecs in a short job</source>
        <translation>Ressourcenordner, Datenordner und Bildcodecs in einem kurzen Auftrag prüfen</translation>
    </message>
    <message>
        <source>S&amp;ettings...</source>
        <translation>&amp;Einstellungen …</translation>
    </message>
    <message>
        <source>Language, lab name, data folder, log level and job queue</source>
        <translation>Sprache, Laborname, Datenordner, Protokollstufe und Auftragswarteschlange</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About FabricQA</source>
        <translation>Ü&amp;ber FabricQA</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Installation and Paths</source>
        <translation>&amp;Installation und Pfade</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>Aufnehmen &amp;&amp; Bewerten</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Installation</source>
        <translation>Installation</translation>
    </message>
    <message>
        <source>&amp;Calibrate the Rig...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate both cameras and the pair with a printed target, step by step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Grade Models...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Installed grade models, their fit, and refitting them from rated specimens</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ModelsWindow</name>
    <message>
        <source>Refit to see the new model&apos;s cross-validated error here before it is activated.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No usable active model for this scale: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unreadable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(legacy)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Created: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training set: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reproduce: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This file is not a usable model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation type="unfinished">Probe</translation>
    </message>
    <message>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Observer %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean rating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grade</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(no rating)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no results database yet: grade specimens first, or import a feature CSV.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation type="unfinished">Die Ergebnisdatenbank kann nicht gelesen werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added; %1 already in the set.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added: enter the three observers&apos; ratings.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n row(s) imported from %1.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot import %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) of the active model added.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The active model&apos;s feature table &apos;%1&apos; is not available; import a CSV instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add measured specimens</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lot</source>
        <translation type="unfinished">Charge</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished">Methode</translation>
    </message>
    <message>
        <source>Select the specimens that observers rated:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import rated specimens</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature tables (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A refit is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refitting in the job queue...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An activation is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refit first: a model is activated only after its cross-validated error was shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Refitted from %n specimen(s). Check the error above; the active model stays until you activate the new one.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Refit cancelled; the active model stays active.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot refit: %1 The active model stays active.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version %1 is active for new grades (%2); the previous model stays installed and can be activated again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not activated: %1 The active model stays active.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grade Models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grade scale:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Installed models</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version</source>
        <translation type="unfinished">Version</translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished">Status</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Created</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Activate selected version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add from history...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add active model&apos;s set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folds:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeats:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whole grades only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New model (not active)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Activate new model</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OptionForm</name>
    <message>
        <source>default: %1</source>
        <translation>Standard: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OverrideDialog</name>
    <message>
        <source>Override the %1 grade</source>
        <translation>%1-Note überschreiben</translation>
    </message>
    <message>
        <source>Why the measured grade is wrong (kept in the audit log and shown in reports)</source>
        <translation>Warum die gemessene Note falsch ist (wird im Audit-Protokoll gespeichert und in Berichten angezeigt)</translation>
    </message>
    <message>
        <source>Measured grade:</source>
        <translation>Gemessene Note:</translation>
    </message>
    <message>
        <source>New grade:</source>
        <translation>Neue Note:</translation>
    </message>
    <message>
        <source>Who:</source>
        <translation>Wer:</translation>
    </message>
    <message>
        <source>Reason (required):</source>
        <translation>Begründung (erforderlich):</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>Zum Überschreiben ist eine Begründung erforderlich.</translation>
    </message>
    <message>
        <source>An override needs the name of who makes it.</source>
        <translation>Zum Überschreiben ist der Name der ausführenden Person erforderlich.</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ProfileChart</name>
    <message>
        <source>Cross-section: switch the tool on and drag a line on the surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance along the line (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrinkle amplitude (max - min): %1 mm over %2 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No known heights along this line</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::RepeatabilityDialog</name>
    <message>
        <source>Repeatability study %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CV %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R/d2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>r = 2.8 SD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation type="unfinished">PDF exportieren …</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation type="unfinished">CSV exportieren …</translation>
    </message>
    <message numerus="yes">
        <source>Specimen %1, %n repetition(s), re-placed before each. SD: sample standard deviation (the repeatability SD); R/d2: its estimate from the range; r: repeatability limit.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation type="unfinished">CSV exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished">PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished">CSV (*.csv)</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ResultPanel</name>
    <message>
        <source>No stored result for specimen %1 in %2.</source>
        <translation>Kein gespeichertes Ergebnis für Probe %1 in %2.</translation>
    </message>
    <message>
        <source>Specimen %1</source>
        <translation>Probe %1</translation>
    </message>
    <message>
        <source>No result yet</source>
        <translation>Noch kein Ergebnis</translation>
    </message>
    <message>
        <source>Capture &amp; Grade a specimen or open one from the history.</source>
        <translation>Eine Probe mit „Aufnehmen &amp; Bewerten“ prüfen oder eine aus dem Verlauf öffnen.</translation>
    </message>
    <message>
        <source>lot %1</source>
        <translation>Charge %1</translation>
    </message>
    <message>
        <source>%1 cycles</source>
        <translation>%1 Zyklen</translation>
    </message>
    <message>
        <source>captured %1</source>
        <translation>aufgenommen %1</translation>
    </message>
    <message>
        <source>operator %1</source>
        <translation>Bediener %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;incomplete pair&lt;/b&gt;</source>
        <translation>&lt;b&gt;unvollständiges Bildpaar&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1 smoothness</source>
        <translation>Glätte nach %1</translation>
    </message>
    <message>
        <source>%1 pilling</source>
        <translation>Pilling nach %1</translation>
    </message>
    <message>
        <source>continuous score %1</source>
        <translation>kontinuierlicher Wert %1</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>Konfidenz %1</translation>
    </message>
    <message>
        <source>overridden by %1 (measured %2): %3</source>
        <translation>überschrieben von %1 (gemessen %2): %3</translation>
    </message>
    <message>
        <source>model %1</source>
        <translation>Modell %1</translation>
    </message>
    <message>
        <source>Override...</source>
        <translation>Überschreiben …</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>Wrinkle map</source>
        <translation>Knitterkarte</translation>
    </message>
    <message>
        <source>Pill map</source>
        <translation>Pillkarte</translation>
    </message>
    <message>
        <source>Range map</source>
        <translation>Tiefenkarte</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (mm)</source>
        <translation>Knitteramplitude (mm)</translation>
    </message>
    <message>
        <source>Wrinkle sharpness</source>
        <translation>Knitterschärfe</translation>
    </message>
    <message>
        <source>Pill height (mm)</source>
        <translation>Pillhöhe (mm)</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramme</translation>
    </message>
    <message>
        <source>No result is shown.</source>
        <translation>Es wird kein Ergebnis angezeigt.</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>Zum Überschreiben ist eine Begründung erforderlich.</translation>
    </message>
    <message>
        <source>This result has no %1 grade.</source>
        <translation>Dieses Ergebnis hat keine %1-Note.</translation>
    </message>
    <message>
        <source>Override not saved</source>
        <translation>Überschreibung nicht gespeichert</translation>
    </message>
    <message>
        <source>Export PDF report</source>
        <translation>PDF-Bericht exportieren</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Specimen %1 in 3D</source>
        <translation>Probe %1 in 3D</translation>
    </message>
    <message>
        <source>Cannot open in 3D</source>
        <translation>3D-Ansicht kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>PDF exportieren …</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren …</translation>
    </message>
    <message>
        <source>Open in 3D...</source>
        <translation>In 3D öffnen …</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>Merkmal</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Re-graded with the current model; the earlier result is kept in the history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &lt;b&gt;%2&lt;/b&gt; (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test %1 (%2 of %3 specimens graded): %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::SettingsDialog</name>
    <message>
        <source>Data folder</source>
        <translation>Datenordner</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <source>Jobs</source>
        <translation>Aufträge</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>La&amp;b name:</source>
        <translation>La&amp;borname:</translation>
    </message>
    <message>
        <source>&amp;Data folder:</source>
        <translation>&amp;Datenordner:</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>Log le&amp;vel:</source>
        <translation>Pro&amp;tokollstufe:</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Debug</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Changes to the job queue take effect the next time FabricQA starts.</source>
        <translation>Änderungen an der Auftragswarteschlange werden beim nächsten Start von FabricQA wirksam.</translation>
    </message>
    <message>
        <source>Restore &amp;Defaults</source>
        <translation>Standard&amp;werte wiederherstellen</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>shown in the title bar</source>
        <translation>wird in der Titelleiste angezeigt</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::SurfaceViewer</name>
    <message>
        <source>3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Oblique</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The views of every 3D window with this on turn together (compare specimens)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orthographic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertical exaggeration (1x to 100x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour by height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photo texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrinkle ridges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrinkle valleys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pills</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leveling surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Specimen boundary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour bar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Axes (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cross-section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a line on the surface to plot its height profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screenshot...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export surface...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(not in the folder: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 x %2 samples at %3 mm; shown every %4 (still), %5 (moving)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point the surface to read x, y and height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1 mm   y %2 mm   height %3 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screenshot size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width x height in pixels:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screenshot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PLY mesh (*.ply);;STL mesh (*.stl);;Wavefront OBJ (*.obj)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::WelcomePanel</name>
    <message>
        <source>%1 running, %2 queued, %3 done, %4 failed, %5 cancelled</source>
        <translation>%1 laufend, %2 wartend, %3 fertig, %4 fehlgeschlagen, %5 abgebrochen</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>3D fabric wrinkle and pilling grading workstation.</source>
        <translation>Arbeitsplatz zur 3D-Bewertung von Knitterung und Pilling an Textilien.</translation>
    </message>
    <message>
        <source>Lab:</source>
        <translation>Labor:</translation>
    </message>
    <message>
        <source>(not set; see Tools &gt; Settings)</source>
        <translation>(nicht festgelegt; siehe Extras &gt; Einstellungen)</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>Datenordner:</translation>
    </message>
    <message>
        <source>Log file:</source>
        <translation>Protokolldatei:</translation>
    </message>
    <message>
        <source>Settings file:</source>
        <translation>Einstellungsdatei:</translation>
    </message>
    <message>
        <source>Resources:</source>
        <translation>Ressourcen:</translation>
    </message>
    <message>
        <source>Jobs:</source>
        <translation>Aufträge:</translation>
    </message>
    <message>
        <source>Run &amp;Self-test</source>
        <translation>&amp;Selbsttest ausführen</translation>
    </message>
    <message>
        <source>Open &amp;Data Folder</source>
        <translation>&amp;Datenordner öffnen</translation>
    </message>
    <message>
        <source>Libraries: %1</source>
        <translation>Bibliotheken: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::WorkflowLinks</name>
    <message>
        <source>Re-grading %1 with the current model (the earlier result is kept); see the Jobs dock.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
