<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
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
        <translation>分析任务的工作线程数（默认：核心数 − 1）</translation>
    </message>
    <message>
        <source>worker threads reserved for camera jobs (one per camera)</source>
        <translation>为相机任务保留的工作线程数（每台相机一个）</translation>
    </message>
    <message>
        <source>finished jobs kept in the history</source>
        <translation>历史记录中保留的已完成任务数</translation>
    </message>
    <message>
        <source>shortest interval between progress updates of one job, in ms</source>
        <translation>同一任务两次进度更新之间的最短间隔（毫秒）</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
</context>
<context>
    <name>SelfTest</name>
    <message>
        <source>Self-test</source>
        <translation>自检</translation>
    </message>
    <message>
        <source>Resources folder</source>
        <translation>资源文件夹</translation>
    </message>
    <message>
        <source>Data folder write/read</source>
        <translation>数据文件夹读写</translation>
    </message>
    <message>
        <source>Image codec round trip</source>
        <translation>图像编解码往返</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::AboutDialog</name>
    <message>
        <source>About FabricQA</source>
        <translation>关于 FabricQA</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>A workstation for textile QA labs: it reconstructs a fabric specimen&apos;s surface in 3D from a calibrated stereo pair of cameras and grades wrinkling and pilling from it.</source>
        <translation>面向纺织品质检实验室的工作站：利用经过标定的双目相机对织物试样表面进行三维重建，并据此评定起皱和起球等级。</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>库</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>&amp;Copy versions</source>
        <translation>复制版本信息(&amp;C)</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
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
        <translation>像素饱和：白 %1 %，黑 %2 % - 请调整曝光</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>DISCONNECTED</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
    <message>
        <source>%1 | %2 x %3 | %4 fps | sharpness %5</source>
        <translation>%1 | %2 x %3 | %4 fps | 清晰度 %5</translation>
    </message>
    <message>
        <source> | live view off</source>
        <translation> | 实时画面已关闭</translation>
    </message>
    <message>
        <source>Live view is off</source>
        <translation>实时画面已关闭</translation>
    </message>
    <message>
        <source>%1 camera: %2 (%3)</source>
        <translation>%1相机：%2（%3）</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>SIMULATED</source>
        <translation>模拟</translation>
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
        <translation type="unfinished">设置</translation>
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
        <translation>试样 %1：正在采集，随后评级（见“任务”面板）。现在可以录入下一个试样。</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>试样</translation>
    </message>
    <message>
        <source>Specimen &amp;ID:</source>
        <translation>试样编号(&amp;I)：</translation>
    </message>
    <message>
        <source>&amp;Lot:</source>
        <translation>批号(&amp;L)：</translation>
    </message>
    <message>
        <source>&amp;Fabric:</source>
        <translation>织物(&amp;F)：</translation>
    </message>
    <message>
        <source>Fi&amp;bre content:</source>
        <translation>纤维成分(&amp;B)：</translation>
    </message>
    <message>
        <source>C&amp;onstruction:</source>
        <translation>织物结构(&amp;O)：</translation>
    </message>
    <message>
        <source>Colo&amp;ur:</source>
        <translation>颜色(&amp;U)：</translation>
    </message>
    <message>
        <source>Test &amp;method:</source>
        <translation>测试方法(&amp;M)：</translation>
    </message>
    <message>
        <source>&amp;Cycles (wash / abrasion):</source>
        <translation>循环次数（洗涤 / 摩擦）(&amp;C)：</translation>
    </message>
    <message>
        <source>O&amp;perator:</source>
        <translation>操作员(&amp;P)：</translation>
    </message>
    <message>
        <source>scan or type, Enter starts</source>
        <translation>扫码或输入，按 Enter 开始</translation>
    </message>
    <message>
        <source>SIMULATED specimen (no camera attached)</source>
        <translation>模拟试样（未连接相机）</translation>
    </message>
    <message>
        <source>The simulated rig renders this specimen; it is not a real measurement.</source>
        <translation>此试样由模拟装置渲染生成，并非真实测量。</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>纹理：</translation>
    </message>
    <message>
        <source>Wrinkle severity (0-1):</source>
        <translation>起皱程度（0-1）：</translation>
    </message>
    <message>
        <source>Pilling grade (5-1):</source>
        <translation>起球等级（5-1）：</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>随机种子：</translation>
    </message>
    <message>
        <source>Captures at %1 x %2 (scale %3; setting capture/simulated_scale).</source>
        <translation>采集分辨率为 %1 x %2（缩放 %3；设置项 capture/simulated_scale）。</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>采集 &amp;&amp; 评级</translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Start a test (its ID), then capture its %n specimen(s).</source>
        <translation type="unfinished">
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
        <translation>采集 %1</translation>
    </message>
    <message>
        <source>Grade %1</source>
        <translation>评级 %1</translation>
    </message>
    <message>
        <source>Enter or scan a specimen ID first.</source>
        <translation>请先输入或扫描试样编号。</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is being captured or graded right now; use a new ID.</source>
        <translation>试样编号“%1”正在采集或评级中，请使用新的编号。</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>无法读取结果数据库：%1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <source>Grading failed: %1</source>
        <translation>评级失败：%1</translation>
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
        <translation type="unfinished">从</translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished">至</translation>
    </message>
    <message>
        <source>any</source>
        <translation type="unfinished">全部</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished">浏览…</translation>
    </message>
    <message>
        <source>Date range:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation type="unfinished">批号：</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation type="unfinished">方法：</translation>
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
        <translation>暂无结果：%1 不存在。</translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation>（已人工修正）</translation>
    </message>
    <message numerus="yes">
        <source>%n result(s) in %1</source>
        <translation>
            <numerusform>%1 中有 %n 条结果</numerusform>
        </translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>批号：</translation>
    </message>
    <message>
        <source>Specimen:</source>
        <translation>试样：</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>方法：</translation>
    </message>
    <message>
        <source>any</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <source>Captured (UTC)</source>
        <translation>采集时间（UTC）</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>试样</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>批号</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>平整度</translation>
    </message>
    <message>
        <source>Pilling</source>
        <translation>起球</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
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
        <translation>排队中</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1/%2 %3</source>
        <translation>%1/%2 %3</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>进度</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>用时</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>清除已结束任务</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LivePreview</name>
    <message>
        <source>Stop live view</source>
        <translation>停止实时画面</translation>
    </message>
    <message>
        <source>Start live view</source>
        <translation>开始实时画面</translation>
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
            <numerusform>此处未显示 %n 行日志（同时产生过多）；日志文件中有完整记录</numerusform>
        </translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>显示(&amp;S)：</translation>
    </message>
    <message>
        <source>Debug and above</source>
        <translation>调试及以上</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>信息及以上</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>警告和错误</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>仅错误</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::MainWindow</name>
    <message>
        <source>%1 finished in %2</source>
        <translation>%1 已完成，用时 %2</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>FabricQA</source>
        <translation>FabricQA</translation>
    </message>
    <message>
        <source>FabricQA - %1</source>
        <translation>FabricQA - %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open Data Folder</source>
        <translation>打开数据文件夹(&amp;O)</translation>
    </message>
    <message>
        <source>Show the folder where sessions and results are kept</source>
        <translation>显示存放会话和结果的文件夹</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation>工具栏</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Self-test</source>
        <translation>自检(&amp;S)</translation>
    </message>
    <message>
        <source>Check the resources folder, the data folder and the image codecs in a short job</source>
        <translation>通过一个简短任务检查资源文件夹、数据文件夹和图像编解码器</translation>
    </message>
    <message>
        <source>S&amp;ettings...</source>
        <translation>设置(&amp;E)…</translation>
    </message>
    <message>
        <source>Language, lab name, data folder, log level and job queue</source>
        <translation>语言、实验室名称、数据文件夹、日志级别和任务队列</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About FabricQA</source>
        <translation>关于 FabricQA(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Installation and Paths</source>
        <translation>安装与路径(&amp;I)</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>采集 &amp;&amp; 评级</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <source>Installation</source>
        <translation>安装</translation>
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
        <translation type="unfinished">试样</translation>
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
        <translation type="unfinished">无法读取结果数据库：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added; %1 already in the set.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added: enter the three observers&apos; ratings.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n row(s) imported from %1.</source>
        <translation type="unfinished">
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
        <translation type="unfinished">批号</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished">方法</translation>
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
        <translation type="unfinished">版本</translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished">状态</translation>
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
        <translation>默认值：%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OverrideDialog</name>
    <message>
        <source>Override the %1 grade</source>
        <translation>人工修正 %1 等级</translation>
    </message>
    <message>
        <source>Why the measured grade is wrong (kept in the audit log and shown in reports)</source>
        <translation>测得等级有误的原因（记入审计日志并显示在报告中）</translation>
    </message>
    <message>
        <source>Measured grade:</source>
        <translation>测得等级：</translation>
    </message>
    <message>
        <source>New grade:</source>
        <translation>新等级：</translation>
    </message>
    <message>
        <source>Who:</source>
        <translation>修正人：</translation>
    </message>
    <message>
        <source>Reason (required):</source>
        <translation>原因（必填）：</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>人工修正必须填写原因。</translation>
    </message>
    <message>
        <source>An override needs the name of who makes it.</source>
        <translation>人工修正必须填写修正人姓名。</translation>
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
        <translation type="unfinished">导出 PDF…</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation type="unfinished">导出 CSV…</translation>
    </message>
    <message numerus="yes">
        <source>Specimen %1, %n repetition(s), re-placed before each. SD: sample standard deviation (the repeatability SD); R/d2: its estimate from the range; r: repeatability limit.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation type="unfinished">导出 CSV</translation>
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
        <translation>%2 中没有试样 %1 的已存结果。</translation>
    </message>
    <message>
        <source>Specimen %1</source>
        <translation>试样 %1</translation>
    </message>
    <message>
        <source>No result yet</source>
        <translation>暂无结果</translation>
    </message>
    <message>
        <source>Capture &amp; Grade a specimen or open one from the history.</source>
        <translation>请通过“采集 &amp; 评级”处理一个试样，或从历史记录中打开一个。</translation>
    </message>
    <message>
        <source>lot %1</source>
        <translation>批号 %1</translation>
    </message>
    <message>
        <source>%1 cycles</source>
        <translation>%1 次循环</translation>
    </message>
    <message>
        <source>captured %1</source>
        <translation>采集于 %1</translation>
    </message>
    <message>
        <source>operator %1</source>
        <translation>操作员 %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;incomplete pair&lt;/b&gt;</source>
        <translation>&lt;b&gt;图像对不完整&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1 smoothness</source>
        <translation>%1 平整度</translation>
    </message>
    <message>
        <source>%1 pilling</source>
        <translation>%1 起球</translation>
    </message>
    <message>
        <source>continuous score %1</source>
        <translation>连续评分 %1</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>置信度 %1</translation>
    </message>
    <message>
        <source>overridden by %1 (measured %2): %3</source>
        <translation>由 %1 人工修正（测得 %2）：%3</translation>
    </message>
    <message>
        <source>model %1</source>
        <translation>模型 %1</translation>
    </message>
    <message>
        <source>Override...</source>
        <translation>人工修正…</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>照片</translation>
    </message>
    <message>
        <source>Wrinkle map</source>
        <translation>起皱图</translation>
    </message>
    <message>
        <source>Pill map</source>
        <translation>起球图</translation>
    </message>
    <message>
        <source>Range map</source>
        <translation>深度图</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (mm)</source>
        <translation>起皱幅度（mm）</translation>
    </message>
    <message>
        <source>Wrinkle sharpness</source>
        <translation>起皱锐度</translation>
    </message>
    <message>
        <source>Pill height (mm)</source>
        <translation>毛球高度（mm）</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>直方图</translation>
    </message>
    <message>
        <source>No result is shown.</source>
        <translation>当前未显示任何结果。</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>人工修正必须填写原因。</translation>
    </message>
    <message>
        <source>This result has no %1 grade.</source>
        <translation>此结果没有 %1 等级。</translation>
    </message>
    <message>
        <source>Override not saved</source>
        <translation>人工修正未保存</translation>
    </message>
    <message>
        <source>Export PDF report</source>
        <translation>导出 PDF 报告</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>导出 CSV</translation>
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
        <translation>导出失败</translation>
    </message>
    <message>
        <source>Specimen %1 in 3D</source>
        <translation>试样 %1 三维视图</translation>
    </message>
    <message>
        <source>Cannot open in 3D</source>
        <translation>无法以三维方式打开</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>导出 PDF…</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Open in 3D...</source>
        <translation>以三维方式打开…</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>特征</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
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
        <translation>数据文件夹</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Jobs</source>
        <translation>任务</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>La&amp;b name:</source>
        <translation>实验室名称(&amp;B)：</translation>
    </message>
    <message>
        <source>&amp;Data folder:</source>
        <translation>数据文件夹(&amp;D)：</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Log le&amp;vel:</source>
        <translation>日志级别(&amp;V)：</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>调试</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Changes to the job queue take effect the next time FabricQA starts.</source>
        <translation>任务队列的更改将在下次启动 FabricQA 时生效。</translation>
    </message>
    <message>
        <source>Restore &amp;Defaults</source>
        <translation>恢复默认值(&amp;D)</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>确定</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>shown in the title bar</source>
        <translation>显示在标题栏中</translation>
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
        <translation>运行中 %1，排队中 %2，已完成 %3，失败 %4，已取消 %5</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>3D fabric wrinkle and pilling grading workstation.</source>
        <translation>织物起皱与起球三维评级工作站。</translation>
    </message>
    <message>
        <source>Lab:</source>
        <translation>实验室：</translation>
    </message>
    <message>
        <source>(not set; see Tools &gt; Settings)</source>
        <translation>（未设置；请见 工具 &gt; 设置）</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>数据文件夹：</translation>
    </message>
    <message>
        <source>Log file:</source>
        <translation>日志文件：</translation>
    </message>
    <message>
        <source>Settings file:</source>
        <translation>设置文件：</translation>
    </message>
    <message>
        <source>Resources:</source>
        <translation>资源：</translation>
    </message>
    <message>
        <source>Jobs:</source>
        <translation>任务：</translation>
    </message>
    <message>
        <source>Run &amp;Self-test</source>
        <translation>运行自检(&amp;S)</translation>
    </message>
    <message>
        <source>Open &amp;Data Folder</source>
        <translation>打开数据文件夹(&amp;D)</translation>
    </message>
    <message>
        <source>Libraries: %1</source>
        <translation>库：%1</translation>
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
