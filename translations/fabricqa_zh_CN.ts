<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>DatabaseCheck</name>
    <message>
        <source>Results database is read-only</source>
        <translation>结果数据库为只读</translation>
    </message>
    <message>
        <source>%1.

FabricQA opens it read-only: captures are disabled.</source>
        <translation>%1。

FabricQA 以只读方式打开它：采集功能已禁用。</translation>
    </message>
    <message>
        <source>Results database cannot be used</source>
        <translation>结果数据库无法使用</translation>
    </message>
    <message>
        <source>%1

Start a new, empty database? The old file is renamed, not deleted or overwritten, so it can still be examined or recovered.</source>
        <translation>%1

是否新建一个空数据库？旧文件会被重命名，不会被删除或覆盖，因此仍可检查或恢复。</translation>
    </message>
    <message>
        <source>Start a new database</source>
        <translation>新建数据库</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>退出</translation>
    </message>
    <message>
        <source>New results database</source>
        <translation>新结果数据库</translation>
    </message>
    <message>
        <source>The old database was renamed to
%1
A new one is created at
%2</source>
        <translation>旧数据库已重命名为
%1
新数据库创建于
%2</translation>
    </message>
</context>
<context>
    <name>ModelSummary</name>
    <message>
        <source>no fit statistics</source>
        <translation>无拟合统计</translation>
    </message>
    <message>
        <source>R² %1, LOO error %2 grades</source>
        <translation>R² %1，留一法误差 %2 级</translation>
    </message>
    <message>
        <source>CV accuracy %1, within half a grade %2</source>
        <translation>交叉验证准确率 %1，半级以内 %2</translation>
    </message>
    <message>
        <source>The model file has no fit statistics.</source>
        <translation>模型文件中没有拟合统计信息。</translation>
    </message>
    <message>
        <source>Rated specimens: %1</source>
        <translation>已评定试样：%1</translation>
    </message>
    <message>
        <source>R² (combined, training set): %1</source>
        <translation>R²（综合，训练集）：%1</translation>
    </message>
    <message>
        <source>R² %1 alone: %2</source>
        <translation>仅 %1 的 R²：%2</translation>
    </message>
    <message>
        <source>Fit RMSE: %1 grades</source>
        <translation>拟合 RMSE：%1 级</translation>
    </message>
    <message>
        <source>Leave-one-out RMSE: %1 grades (largest error %2 grades)</source>
        <translation>留一法 RMSE：%1 级（最大误差 %2 级）</translation>
    </message>
    <message>
        <source>Specimens: %1, predictions: %2</source>
        <translation>试样：%1，预测：%2</translation>
    </message>
    <message>
        <source>Cross-validated accuracy: %1 (SD over repeats %2)</source>
        <translation>交叉验证准确率：%1（各次重复间标准差 %2）</translation>
    </message>
    <message>
        <source>Within half a grade: %1</source>
        <translation>半级以内：%1</translation>
    </message>
    <message>
        <source>Within one grade: %1</source>
        <translation>一级以内：%1</translation>
    </message>
    <message>
        <source>Mean absolute error: %1 grades</source>
        <translation>平均绝对误差：%1 级</translation>
    </message>
    <message>
        <source>Confusion table (rows: visual grade, columns: predicted grade), summed over repeats:</source>
        <translation>混淆表（行：目测等级，列：预测等级），各次重复累加：</translation>
    </message>
    <message>
        <source>Per grade (Table 5.2 layout):</source>
        <translation>按等级（表 5.2 格式）：</translation>
    </message>
    <message>
        <source>Misclassified:</source>
        <translation>误判：</translation>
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
        <translation>让两台相机都能看到整个标定板。</translation>
    </message>
    <message>
        <source>Hold the target still.</source>
        <translation>请保持标定板静止。</translation>
    </message>
    <message>
        <source>Tilt the target more (up to about 40 degrees).</source>
        <translation>将标定板再倾斜一些（最多约 40 度）。</translation>
    </message>
    <message>
        <source>Bring the target closer so that it fills more of the image.</source>
        <translation>将标定板移近一些，使其在图像中占据更大面积。</translation>
    </message>
    <message>
        <source>Move the target farther away.</source>
        <translation>将标定板移远一些。</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the left.</source>
        <translation>将标定板移到左侧尚未覆盖的区域。</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the right.</source>
        <translation>将标定板移到右侧尚未覆盖的区域。</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the top.</source>
        <translation>将标定板移到顶部尚未覆盖的区域。</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the bottom.</source>
        <translation>将标定板移到底部尚未覆盖的区域。</translation>
    </message>
    <message>
        <source>Enough views: continue to compute the calibration.</source>
        <translation>视角已足够：请继续计算标定。</translation>
    </message>
    <message>
        <source>Capture views</source>
        <translation>采集视角</translation>
    </message>
    <message>
        <source>Move the target through the field of view, tilting it. A view is taken when the target is still and the view adds something; the green cells show where target points fell so far.</source>
        <translation>在视野中移动并倾斜标定板。当标定板静止且该视角带来新信息时即采集一个视角；绿色格子表示目前标定点已覆盖的位置。</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>大小</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>倾斜</translation>
    </message>
    <message>
        <source>Capture automatically when the target is still and the view is new</source>
        <translation>标定板静止且视角为新视角时自动采集</translation>
    </message>
    <message>
        <source>Simulated rig: move the target to its next scripted pose after each capture</source>
        <translation>模拟装置：每次采集后将标定板移到下一个预设姿态</translation>
    </message>
    <message>
        <source>Capture view</source>
        <translation>采集视角</translation>
    </message>
    <message>
        <source>Next simulated pose</source>
        <translation>下一个模拟姿态</translation>
    </message>
    <message>
        <source>Discard all views</source>
        <translation>丢弃所有视角</translation>
    </message>
    <message>
        <source>The capture failed: %1</source>
        <translation>采集失败：%1</translation>
    </message>
    <message>
        <source>The simulated rig cannot hold this target: %1</source>
        <translation>模拟装置无法放置此标定板：%1</translation>
    </message>
    <message>
        <source>Live view cannot start: %1</source>
        <translation>无法启动实时画面：%1</translation>
    </message>
    <message>
        <source>Right camera: %1</source>
        <translation>右相机：%1</translation>
    </message>
    <message>
        <source>Left camera: %1</source>
        <translation>左相机：%1</translation>
    </message>
    <message>
        <source> - left: </source>
        <translation> - 左：</translation>
    </message>
    <message>
        <source>, right: </source>
        <translation>，右：</translation>
    </message>
    <message numerus="yes">
        <source>%n point(s)</source>
        <translation>
            <numerusform>%n 个点</numerusform>
        </translation>
    </message>
    <message>
        <source> (dropped)</source>
        <translation>（已剔除）</translation>
    </message>
    <message>
        <source>%1 was captured but the target was not found at full resolution; it will not be used.</source>
        <translation>%1 已采集，但在全分辨率下未找到标定板；该视角将不被使用。</translation>
    </message>
    <message numerus="yes">
        <source>%n usable view(s)</source>
        <translation>
            <numerusform>%n 个可用视角</numerusform>
        </translation>
    </message>
    <message>
        <source> - capturing...</source>
        <translation> - 正在采集…</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibPreviewView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation>正在等待相机…</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibReviewPage</name>
    <message>
        <source>Compute and review</source>
        <translation>计算与检查</translation>
    </message>
    <message>
        <source>Click a view&apos;s bars to leave it out (or take it back); the calibration is computed again.</source>
        <translation>点击某个视角的柱条可将其剔除（或重新纳入）；标定将重新计算。</translation>
    </message>
    <message>
        <source>Reprojection error per view (px)</source>
        <translation>各视角的重投影误差（px）</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>左相机</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右相机</translation>
    </message>
    <message>
        <source>Computing: %1</source>
        <translation>正在计算：%1</translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>标定失败：%1</translation>
    </message>
    <message>
        <source>Computing...</source>
        <translation>正在计算…</translation>
    </message>
    <message>
        <source>Computing again...</source>
        <translation>正在重新计算…</translation>
    </message>
    <message numerus="yes">
        <source>Calibrated from %n view(s).</source>
        <translation>
            <numerusform>基于 %n 个视角完成标定。</numerusform>
        </translation>
    </message>
    <message>
        <source>Rectified vertical error of the matched target points: %1 px RMS, %2 px max (the lines must run through the same features in both images).</source>
        <translation>校正后匹配标定点的垂直误差：%1 px RMS，最大 %2 px（两幅图像中的线条必须穿过相同的特征）。</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>%1 (dropped)</source>
        <translation>%1（已剔除）</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>fx (px)</source>
        <translation>fx (px)</translation>
    </message>
    <message>
        <source>fy (px)</source>
        <translation>fy (px)</translation>
    </message>
    <message>
        <source>cx (px)</source>
        <translation>cx (px)</translation>
    </message>
    <message>
        <source>cy (px)</source>
        <translation>cy (px)</translation>
    </message>
    <message>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <source>k2</source>
        <translation>k2</translation>
    </message>
    <message>
        <source>p1</source>
        <translation>p1</translation>
    </message>
    <message>
        <source>p2</source>
        <translation>p2</translation>
    </message>
    <message>
        <source>k3</source>
        <translation>k3</translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <source>coverage</source>
        <translation>覆盖率</translation>
    </message>
    <message>
        <source>Stereo RMS %1 px, baseline %2 mm, model %3.</source>
        <translation>双目 RMS %1 px，基线 %2 mm，模型 %3。</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibSavePage</name>
    <message>
        <source>Save and activate</source>
        <translation>保存并启用</translation>
    </message>
    <message>
        <source>Saved as %1 and made the active calibration.</source>
        <translation>已保存为 %1，并设为当前使用的标定。</translation>
    </message>
    <message>
        <source>Not saved: %1. The calibration that was active stays active.</source>
        <translation>未保存：%1。原先使用的标定保持不变。</translation>
    </message>
    <message>
        <source>The new calibration %1 is kept as a new version in %2. The active calibration now is %3; it stays active unless the new one is saved and reads back.</source>
        <translation>新标定 %1 作为新版本保存在 %2 中。当前使用的标定为 %3；除非新标定已保存并能成功读回，否则当前标定保持不变。</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibTargetPage</name>
    <message>
        <source>Calibration target</source>
        <translation>标定板</translation>
    </message>
    <message>
        <source>Choose the target you will hold in front of both cameras and enter its dimensions. Print it at 100 % and check the printed ruler before use.</source>
        <translation>选择要放在两台相机前的标定板，并输入其尺寸。请按 100 % 比例打印，并在使用前核对打印出的标尺。</translation>
    </message>
    <message>
        <source>Chessboard</source>
        <translation>棋盘格</translation>
    </message>
    <message>
        <source>Symmetric circle grid</source>
        <translation>对称圆点阵列</translation>
    </message>
    <message>
        <source>Asymmetric circle grid</source>
        <translation>非对称圆点阵列</translation>
    </message>
    <message>
        <source>Two-plane circle target (reference)</source>
        <translation>双平面圆点标定板（参考）</translation>
    </message>
    <message>
        <source>ChArUco board</source>
        <translation>ChArUco 标定板</translation>
    </message>
    <message>
        <source>0.7 x square</source>
        <translation>0.7 x 方格边长</translation>
    </message>
    <message>
        <source>Columns:</source>
        <translation>列数：</translation>
    </message>
    <message>
        <source>Rows:</source>
        <translation>行数：</translation>
    </message>
    <message>
        <source>Spacing:</source>
        <translation>间距：</translation>
    </message>
    <message>
        <source>Circle diameter:</source>
        <translation>圆点直径：</translation>
    </message>
    <message>
        <source>Fold offset:</source>
        <translation>折叠偏移：</translation>
    </message>
    <message>
        <source>Marker side:</source>
        <translation>标记边长：</translation>
    </message>
    <message>
        <source>Dictionary:</source>
        <translation>字典：</translation>
    </message>
    <message>
        <source>Target:</source>
        <translation>标定板：</translation>
    </message>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter</translation>
    </message>
    <message>
        <source>Print target...</source>
        <translation>打印标定板…</translation>
    </message>
    <message>
        <source>Paper:</source>
        <translation>纸张：</translation>
    </message>
    <message>
        <source>This target cannot be used: %1</source>
        <translation>此标定板无法使用：%1</translation>
    </message>
    <message>
        <source>Print target</source>
        <translation>打印标定板</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <source>Written %1. Print it at 100 % (no fit to page) and check the ruler.</source>
        <translation>已写入 %1。请按 100 % 比例打印（不要缩放至页面大小），并核对标尺。</translation>
    </message>
    <message>
        <source>The target could not be written: %1</source>
        <translation>无法写入标定板：%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibWizard</name>
    <message>
        <source>Calibrate the rig</source>
        <translation>标定装置</translation>
    </message>
    <message>
        <source>Calibration: capture %1</source>
        <translation>标定：采集 %1</translation>
    </message>
    <message>
        <source>Capture and detect</source>
        <translation>采集与检测</translation>
    </message>
    <message numerus="yes">
        <source>Calibration: compute (%n view(s))</source>
        <translation>
            <numerusform>标定：计算（%n 个视角）</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>标定</translation>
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
        <translation>相机忙：%1</translation>
    </message>
    <message>
        <source> | in focus %1 %</source>
        <translation> | 合焦 %1 %</translation>
    </message>
    <message>
        <source>Camera disconnected</source>
        <translation>相机已断开</translation>
    </message>
    <message>
        <source>The camera stopped answering.</source>
        <translation>相机停止响应。</translation>
    </message>
    <message>
        <source>Check the USB cable and that the camera is switched on and awake; it is reopened automatically, live view resumes by itself.</source>
        <translation>请检查 USB 线缆，并确认相机已开机且未休眠；相机会自动重新打开，实时画面会自行恢复。</translation>
    </message>
    <message>
        <source>The camera cannot be opened</source>
        <translation>无法打开相机</translation>
    </message>
    <message>
        <source>Opening is retried every second while live view is on.</source>
        <translation>实时画面开启期间，每秒重试打开一次。</translation>
    </message>
    <message>
        <source>Live view stopped</source>
        <translation>实时画面已停止</translation>
    </message>
    <message>
        <source>Peaking</source>
        <translation>峰值对焦</translation>
    </message>
    <message>
        <source>Focus peaking: tints the edges that are in focus</source>
        <translation>峰值对焦：为合焦的边缘着色</translation>
    </message>
    <message>
        <source>Peaking threshold: edges stronger than this are tinted (lower shows more)</source>
        <translation>峰值对焦阈值：强于此值的边缘会被着色（越低显示越多）</translation>
    </message>
    <message>
        <source>Loupe</source>
        <translation>放大镜</translation>
    </message>
    <message>
        <source>Shows live-view pixels at 1:1 or 2:1; click or hover the point to inspect</source>
        <translation>以 1:1 或 2:1 显示实时画面像素；点击或悬停在要查看的位置</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>The camera&apos;s own settings</source>
        <translation>相机自身的设置</translation>
    </message>
    <message>
        <source>No grid</source>
        <translation>无网格</translation>
    </message>
    <message>
        <source>Thirds</source>
        <translation>三分线</translation>
    </message>
    <message>
        <source>Fine grid</source>
        <translation>细网格</translation>
    </message>
    <message>
        <source>Framing grid</source>
        <translation>构图网格</translation>
    </message>
    <message>
        <source>Loupe magnification</source>
        <translation>放大镜倍率</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraSettingsPanel</name>
    <message>
        <source>Reading the camera&apos;s settings...</source>
        <translation>正在读取相机设置…</translation>
    </message>
    <message>
        <source>The settings cannot be read: %1</source>
        <translation>无法读取设置：%1</translation>
    </message>
    <message>
        <source>Setting %1 to %2...</source>
        <translation>正在将 %1 设为 %2…</translation>
    </message>
    <message>
        <source>%1 is now %2.</source>
        <translation>%1 现在为 %2。</translation>
    </message>
    <message>
        <source>The camera did not take %1 = %2: %3</source>
        <translation>相机未接受 %1 = %2：%3</translation>
    </message>
    <message>
        <source>Aperture</source>
        <translation>光圈</translation>
    </message>
    <message>
        <source>Shutter speed</source>
        <translation>快门速度</translation>
    </message>
    <message>
        <source>ISO</source>
        <translation>ISO</translation>
    </message>
    <message>
        <source>White balance</source>
        <translation>白平衡</translation>
    </message>
    <message>
        <source>Image format</source>
        <translation>图像格式</translation>
    </message>
    <message>
        <source>Capture target</source>
        <translation>存储位置</translation>
    </message>
    <message>
        <source>Focus mode</source>
        <translation>对焦模式</translation>
    </message>
    <message>
        <source>unknown (not readable)</source>
        <translation>未知（无法读取）</translation>
    </message>
    <message>
        <source>not offered (the simulated rig renders one fixed exposure)</source>
        <translation>不提供（模拟装置只渲染一种固定曝光）</translation>
    </message>
    <message>
        <source>not offered by this camera</source>
        <translation>此相机不提供</translation>
    </message>
    <message>
        <source>Read-only on this camera</source>
        <translation>此相机上为只读</translation>
    </message>
    <message>
        <source>Read settings from the camera</source>
        <translation>从相机读取设置</translation>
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
        <translation>采集功能已禁用：%1</translation>
    </message>
    <message numerus="yes">
        <source>Start a test (its ID), then capture its %n specimen(s).</source>
        <translation>
            <numerusform>请先开始一项测试（输入其编号），然后采集其 %n 个试样。</numerusform>
        </translation>
    </message>
    <message>
        <source>Test %1: specimen %2 of %3 next.</source>
        <translation>测试 %1：下一个是第 %2 个试样（共 %3 个）。</translation>
    </message>
    <message>
        <source>Test %1 has all %2 specimens; start the next test.</source>
        <translation>测试 %1 的 %2 个试样已全部完成；请开始下一项测试。</translation>
    </message>
    <message>
        <source>Test %1 started (%2).</source>
        <translation>测试 %1 已开始（%2）。</translation>
    </message>
    <message>
        <source>Specimen %1 has no stored capture to re-grade.</source>
        <translation>试样 %1 没有可重新评级的已存采集数据。</translation>
    </message>
    <message>
        <source>Specimen %1: re-grading its stored capture with the current model (the old result is kept).</source>
        <translation>试样 %1：正在用当前模型重新评级其已存采集数据（保留旧结果）。</translation>
    </message>
    <message>
        <source>Re-grade the stored capture of %1</source>
        <translation>重新评级 %1 的已存采集数据</translation>
    </message>
    <message>
        <source>Start a test first (Triplicate test: enter its ID, then Start test).</source>
        <translation>请先开始一项测试（三试样测试：输入其编号，然后点击“开始测试”）。</translation>
    </message>
    <message>
        <source>Test %1 has all its specimens; start the next test.</source>
        <translation>测试 %1 的试样已全部完成；请开始下一项测试。</translation>
    </message>
    <message>
        <source>Specimen %1: %2 repetitions queued (study %3); the spread is shown when all are graded.</source>
        <translation>试样 %1：已排队 %2 次重复（研究 %3）；全部评级后显示离散程度。</translation>
    </message>
    <message>
        <source>Specimen %1 (%2 of %3 of test %4): capturing, then grading.</source>
        <translation>试样 %1（测试 %4 的第 %2 个，共 %3 个）：正在采集，随后评级。</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <source>Capture:</source>
        <translation>采集：</translation>
    </message>
    <message>
        <source>&amp;Test ID:</source>
        <translation>测试编号(&amp;T)：</translation>
    </message>
    <message>
        <source>&amp;Repetitions:</source>
        <translation>重复次数(&amp;R)：</translation>
    </message>
    <message>
        <source>Single specimen</source>
        <translation>单个试样</translation>
    </message>
    <message>
        <source>Triplicate test (3 specimens)</source>
        <translation>三试样测试（3 个试样）</translation>
    </message>
    <message>
        <source>Repeatability study (same specimen N times)</source>
        <translation>重复性研究（同一试样 N 次）</translation>
    </message>
    <message>
        <source>Start test</source>
        <translation>开始测试</translation>
    </message>
    <message>
        <source>e.g. T-2026-001</source>
        <translation>例如 T-2026-001</translation>
    </message>
    <message>
        <source>The specimen is placed on the table again before every repetition.</source>
        <translation>每次重复前都要将试样重新放到台面上。</translation>
    </message>
    <message>
        <source>Captures are refused: %1</source>
        <translation>已拒绝采集：%1</translation>
    </message>
    <message>
        <source>Calibration: %1 (%2)</source>
        <translation>标定：%1（%2）</translation>
    </message>
    <message numerus="yes">
        <source>Calibration: %1, %n day(s) old</source>
        <translation>
            <numerusform>标定：%1，已有 %n 天</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>标定：%1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>Looking for the tethered cameras...</source>
        <translation>正在查找联机相机…</translation>
    </message>
    <message>
        <source>Setting up the rig...</source>
        <translation>正在设置测量装置…</translation>
    </message>
    <message>
        <source>Folder of image pairs to replay</source>
        <translation>要回放的图像对文件夹</translation>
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
        <translation>重新评级 %1</translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation>采集功能已禁用：%1</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is already used in %2; every specimen needs its own ID. Scan or type a new ID, or re-grade the stored capture of &quot;%1&quot; with the current model.</source>
        <translation>试样编号“%1”已在 %2 中使用；每个试样都需要自己的编号。请扫描或输入新编号，或用当前模型重新评级“%1”的已存采集数据。</translation>
    </message>
    <message>
        <source>Enter a test ID first.</source>
        <translation>请先输入测试编号。</translation>
    </message>
    <message>
        <source>Tests cannot be started: %1</source>
        <translation>无法开始测试：%1</translation>
    </message>
    <message>
        <source>Test ID &quot;%1&quot; is already used; give the new test its own ID.</source>
        <translation>测试编号“%1”已被使用；请为新测试指定一个新编号。</translation>
    </message>
    <message>
        <source>A repeatability study needs at least 2 repetitions.</source>
        <translation>重复性研究至少需要 2 次重复。</translation>
    </message>
    <message>
        <source>Re-grading is disabled: %1</source>
        <translation>重新评级功能已禁用：%1</translation>
    </message>
    <message>
        <source>Specimen &quot;%1&quot; is being graded right now; wait until it is done.</source>
        <translation>试样“%1”正在评级中；请等待其完成。</translation>
    </message>
    <message>
        <source>Prepare re-grade %1</source>
        <translation>准备重新评级 %1</translation>
    </message>
    <message>
        <source>Simulated rig (renders simulated specimens; not a real measurement)</source>
        <translation>模拟测量装置（渲染模拟试样；不是真实测量）</translation>
    </message>
    <message>
        <source>Folder replay: %1 (left %2, right %3)</source>
        <translation>文件夹回放：%1（左 %2，右 %3）</translation>
    </message>
    <message>
        <source>Tethered cameras: left %1, right %2</source>
        <translation>联机相机：左 %1，右 %2</translation>
    </message>
    <message>
        <source>The rig is being set up; wait a moment.</source>
        <translation>测量装置正在设置，请稍候。</translation>
    </message>
    <message numerus="yes">
        <source>%n capture(s) are queued or running on this rig; change the rig when they are saved.</source>
        <translation>
            <numerusform>此测量装置上有 %n 个拍摄正在排队或进行中；请在保存后再更换测量装置。</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose the folder to replay first.</source>
        <translation>请先选择要回放的文件夹。</translation>
    </message>
    <message>
        <source>Only one camera detected: %1. The stereo rig needs a second camera: connect and switch on the second one, then Rescan.</source>
        <translation>只检测到一台相机：%1。立体测量装置需要第二台相机：连接并打开第二台相机，然后点击“重新扫描”。</translation>
    </message>
    <message>
        <source>A camera was detected but cannot be used: %1. Then Rescan.</source>
        <translation>检测到相机但无法使用：%1。处理后点击“重新扫描”。</translation>
    </message>
    <message>
        <source>The folder %1 cannot be replayed: %2</source>
        <translation>文件夹 %1 无法回放：%2</translation>
    </message>
    <message>
        <source>The tethered cameras cannot be used: %1</source>
        <translation>联机相机无法使用：%1</translation>
    </message>
    <message>
        <source>Using the simulated rig until then.</source>
        <translation>在此之前使用模拟测量装置。</translation>
    </message>
    <message>
        <source>The simulated rig&apos;s sides are fixed; swapping is for tethered cameras and folders.</source>
        <translation>模拟测量装置的左右是固定的；交换仅适用于联机相机和文件夹。</translation>
    </message>
    <message>
        <source>No tethered camera detected: %1</source>
        <translation>未检测到联机相机：%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ExportDialog</name>
    <message>
        <source>Export report</source>
        <translation>导出报告</translation>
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
        <source>any</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Date range:</source>
        <translation>日期范围：</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>批号：</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>方法：</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>文件夹：</translation>
    </message>
    <message>
        <source>File name (.pdf and .csv):</source>
        <translation>文件名（.pdf 和 .csv）：</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation>导出到文件夹</translation>
    </message>
    <message>
        <source>Choose a folder and a file name first.</source>
        <translation>请先选择文件夹和文件名。</translation>
    </message>
    <message>
        <source>The date range ends before it starts.</source>
        <translation>日期范围的结束早于开始。</translation>
    </message>
    <message>
        <source>Export report (%1)</source>
        <translation>导出报告（%1）</translation>
    </message>
    <message>
        <source>Exporting %1 (see the Jobs dock)...</source>
        <translation>正在导出 %1（见“任务”面板）…</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) exported to %1 and %2</source>
        <translation>
            <numerusform>已将 %n 个试样导出到 %1 和 %2</numerusform>
        </translation>
    </message>
    <message>
        <source>The export was cancelled.</source>
        <translation>导出已取消。</translation>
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
        <translation>用当前模型重新评级</translation>
    </message>
    <message>
        <source>Grades the selected capture again; its earlier result is kept.</source>
        <translation>对所选采集数据重新评级；其之前的结果会保留。</translation>
    </message>
    <message>
        <source>Repeatability study...</source>
        <translation>重复性研究…</translation>
    </message>
    <message>
        <source>Export report...</source>
        <translation>导出报告…</translation>
    </message>
    <message>
        <source>One PDF summary report and a CSV of the date range, lot and method chosen</source>
        <translation>按所选日期范围、批号和方法生成一份 PDF 汇总报告和一个 CSV 文件</translation>
    </message>
    <message>
        <source>Test / study</source>
        <translation>测试 / 研究</translation>
    </message>
    <message>
        <source>Grade:</source>
        <translation>等级：</translation>
    </message>
    <message>
        <source>Smoothness (AATCC TM124)</source>
        <translation>平整度（AATCC TM124）</translation>
    </message>
    <message>
        <source>Fuzzing (Cotton Inc.)</source>
        <translation>起毛（Cotton Inc.）</translation>
    </message>
    <message>
        <source>Only results with a grade of this scale in the range on the right</source>
        <translation>仅显示该等级标尺的等级在右侧范围内的结果</translation>
    </message>
    <message>
        <source>Fuzzing</source>
        <translation>起毛</translation>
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
        <translation>正在将左相机的设置复制到右相机…</translation>
    </message>
    <message>
        <source>The settings were not copied: %1</source>
        <translation>设置未复制：%1</translation>
    </message>
    <message>
        <source>Neither camera offers settings that can be copied.</source>
        <translation>两台相机都没有可复制的设置。</translation>
    </message>
    <message numerus="yes">
        <source>%n setting(s) copied to the right camera</source>
        <translation>
            <numerusform>已将 %n 项设置复制到右相机</numerusform>
        </translation>
    </message>
    <message>
        <source>; not copied:</source>
        <translation>；未复制：</translation>
    </message>
    <message>
        <source>; both cameras now have the same settings.</source>
        <translation>；两台相机现在设置相同。</translation>
    </message>
    <message>
        <source>Same settings on both</source>
        <translation>两台相机设置相同</translation>
    </message>
    <message>
        <source>Copies the left camera&apos;s settings to the right camera where both offer them</source>
        <translation>将左相机的设置复制到右相机（仅限两者都提供的设置）</translation>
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
        <translation>标定装置(&amp;C)…</translation>
    </message>
    <message>
        <source>Calibrate both cameras and the pair with a printed target, step by step</source>
        <translation>使用打印的标定板逐步标定两台相机及相机对</translation>
    </message>
    <message>
        <source>&amp;Grade Models...</source>
        <translation>评级模型(&amp;G)…</translation>
    </message>
    <message>
        <source>Installed grade models, their fit, and refitting them from rated specimens</source>
        <translation>已安装的评级模型、其拟合情况，以及基于已评定试样重新拟合</translation>
    </message>
    <message>
        <source>&amp;Export Reports...</source>
        <translation>导出报告(&amp;E)…</translation>
    </message>
    <message>
        <source>One PDF summary report and a CSV of a date range, lot and method (the History tab&apos;s filters)</source>
        <translation>按日期范围、批次和方法生成一份 PDF 汇总报告和一个 CSV 文件（即“历史”页的筛选条件）</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ModelsWindow</name>
    <message>
        <source>Refit to see the new model&apos;s cross-validated error here before it is activated.</source>
        <translation>重新拟合后，新模型的交叉验证误差会在启用前显示在此处。</translation>
    </message>
    <message>
        <source>No usable active model for this scale: %1</source>
        <translation>此等级标尺没有可用的当前模型：%1</translation>
    </message>
    <message>
        <source>unreadable: %1</source>
        <translation>无法读取：%1</translation>
    </message>
    <message>
        <source>(legacy)</source>
        <translation>（旧版）</translation>
    </message>
    <message>
        <source>active</source>
        <translation>当前使用</translation>
    </message>
    <message>
        <source>shipped</source>
        <translation>随附</translation>
    </message>
    <message>
        <source>lab</source>
        <translation>实验室</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>文件：%1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>名称：%1</translation>
    </message>
    <message>
        <source>Created: %1</source>
        <translation>创建时间：%1</translation>
    </message>
    <message>
        <source>Training set: %1</source>
        <translation>训练集：%1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>备注：%1</translation>
    </message>
    <message>
        <source>Reproduce: %1</source>
        <translation>复现：%1</translation>
    </message>
    <message>
        <source>This file is not a usable model: %1</source>
        <translation>此文件不是可用的模型：%1</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>试样</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>Observer %1</source>
        <translation>评级员 %1</translation>
    </message>
    <message>
        <source>Mean rating</source>
        <translation>平均评定值</translation>
    </message>
    <message>
        <source>Grade</source>
        <translation>等级</translation>
    </message>
    <message>
        <source>(no rating)</source>
        <translation>（未评定）</translation>
    </message>
    <message>
        <source>(missing)</source>
        <translation>（缺失）</translation>
    </message>
    <message>
        <source>There is no results database yet: grade specimens first, or import a feature CSV.</source>
        <translation>尚无结果数据库：请先对试样评级，或导入特征 CSV。</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>无法读取结果数据库：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added; %1 already in the set.</source>
        <translation>
            <numerusform>已添加 %n 个试样；%1 个已在训练集中。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added: enter the three observers&apos; ratings.</source>
        <translation>
            <numerusform>已添加 %n 个试样：请输入三位评级员的评定值。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n row(s) imported from %1.</source>
        <translation>
            <numerusform>已从 %1 导入 %n 行。</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot import %1: %2</source>
        <translation>无法导入 %1：%2</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) of the active model added.</source>
        <translation>
            <numerusform>已添加当前模型的 %n 个试样。</numerusform>
        </translation>
    </message>
    <message>
        <source>The active model&apos;s feature table &apos;%1&apos; is not available; import a CSV instead.</source>
        <translation>当前模型的特征表“%1”不可用；请改为导入 CSV。</translation>
    </message>
    <message>
        <source>Add measured specimens</source>
        <translation>添加已测量的试样</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>批号</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>测量时间</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Select the specimens that observers rated:</source>
        <translation>选择经评级员评定过的试样：</translation>
    </message>
    <message>
        <source>Import rated specimens</source>
        <translation>导入已评定的试样</translation>
    </message>
    <message>
        <source>Feature tables (*.csv);;All files (*)</source>
        <translation>特征表 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>A refit is already running.</source>
        <translation>重新拟合已在运行。</translation>
    </message>
    <message>
        <source>Refitting in the job queue...</source>
        <translation>正在任务队列中重新拟合…</translation>
    </message>
    <message>
        <source>An activation is already running.</source>
        <translation>启用操作已在运行。</translation>
    </message>
    <message>
        <source>Refit first: a model is activated only after its cross-validated error was shown.</source>
        <translation>请先重新拟合：只有在显示了交叉验证误差后才能启用模型。</translation>
    </message>
    <message numerus="yes">
        <source>Refitted from %n specimen(s). Check the error above; the active model stays until you activate the new one.</source>
        <translation>
            <numerusform>已基于 %n 个试样重新拟合。请检查上方的误差；在启用新模型之前，当前模型保持不变。</numerusform>
        </translation>
    </message>
    <message>
        <source>Refit cancelled; the active model stays active.</source>
        <translation>重新拟合已取消；当前模型保持不变。</translation>
    </message>
    <message>
        <source>Cannot refit: %1 The active model stays active.</source>
        <translation>无法重新拟合：%1 当前模型保持不变。</translation>
    </message>
    <message>
        <source>Version %1 is active for new grades (%2); the previous model stays installed and can be activated again.</source>
        <translation>版本 %1 已用于新的评级（%2）；之前的模型仍保留安装，可再次启用。</translation>
    </message>
    <message>
        <source>Not activated: %1 The active model stays active.</source>
        <translation>未启用：%1 当前模型保持不变。</translation>
    </message>
    <message>
        <source>Grade Models</source>
        <translation>评级模型</translation>
    </message>
    <message>
        <source>Grade scale:</source>
        <translation>等级标尺：</translation>
    </message>
    <message>
        <source>Installed models</source>
        <translation>已安装的模型</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>Created</source>
        <translation>创建时间</translation>
    </message>
    <message>
        <source>Training rows</source>
        <translation>训练行数</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <source>Activate selected version</source>
        <translation>启用所选版本</translation>
    </message>
    <message>
        <source>Training set</source>
        <translation>训练集</translation>
    </message>
    <message>
        <source>Add from history...</source>
        <translation>从历史记录添加…</translation>
    </message>
    <message>
        <source>Import CSV...</source>
        <translation>导入 CSV…</translation>
    </message>
    <message>
        <source>Add active model&apos;s set</source>
        <translation>添加当前模型的训练集</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>移除所选</translation>
    </message>
    <message>
        <source>Folds:</source>
        <translation>折数：</translation>
    </message>
    <message>
        <source>Repeats:</source>
        <translation>重复次数：</translation>
    </message>
    <message>
        <source>Whole grades only</source>
        <translation>仅整数等级</translation>
    </message>
    <message>
        <source>Refit</source>
        <translation>重新拟合</translation>
    </message>
    <message>
        <source>New model (not active)</source>
        <translation>新模型（未启用）</translation>
    </message>
    <message>
        <source>Activate new model</source>
        <translation>启用新模型</translation>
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
    <message>
        <source>%1 is no grade of %2 (%3).</source>
        <translation>%1 不是 %2 的等级（%3）。</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ProfileChart</name>
    <message>
        <source>Cross-section: switch the tool on and drag a line on the surface</source>
        <translation>截面：打开该工具并在表面上拖出一条线</translation>
    </message>
    <message>
        <source>distance along the line (mm)</source>
        <translation>沿线距离（mm）</translation>
    </message>
    <message>
        <source>height (mm)</source>
        <translation>高度（mm）</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (max - min): %1 mm over %2 mm</source>
        <translation>起皱幅度（最大 - 最小）：%1 mm，跨度 %2 mm</translation>
    </message>
    <message>
        <source>No known heights along this line</source>
        <translation>此线上没有已知高度</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::RepeatabilityDialog</name>
    <message>
        <source>Repeatability study %1</source>
        <translation>重复性研究 %1</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>平均值</translation>
    </message>
    <message>
        <source>SD</source>
        <translation>SD</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>极差</translation>
    </message>
    <message>
        <source>CV %</source>
        <translation>CV %</translation>
    </message>
    <message>
        <source>R/d2</source>
        <translation>R/d2</translation>
    </message>
    <message>
        <source>r = 2.8 SD</source>
        <translation>r = 2.8 SD</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>导出 PDF…</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>导出 CSV…</translation>
    </message>
    <message numerus="yes">
        <source>Specimen %1, %n repetition(s), re-placed before each. SD: sample standard deviation (the repeatability SD); R/d2: its estimate from the range; r: repeatability limit.</source>
        <translation>
            <numerusform>试样 %1，%n 次重复，每次重复前重新放置。SD：样本标准差（重复性标准差）；R/d2：由极差估计的标准差；r：重复性限。</numerusform>
        </translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation>导出 PDF</translation>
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
        <source>Written to %1</source>
        <translation>已写入 %1</translation>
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
        <translation>已用当前模型重新评级；之前的结果保留在历史记录中。</translation>
    </message>
    <message>
        <source>%1: &lt;b&gt;%2&lt;/b&gt; (%3)</source>
        <translation>%1：&lt;b&gt;%2&lt;/b&gt;（%3）</translation>
    </message>
    <message>
        <source>Test %1 (%2 of %3 specimens graded): %4</source>
        <translation>测试 %1（已评级 %2 / %3 个试样）：%4</translation>
    </message>
    <message>
        <source>%1 is no grade of %2 (%3).</source>
        <translation>%1 不是 %2 的等级（%3）。</translation>
    </message>
    <message>
        <source>&lt;b&gt;Warning:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;警告：&lt;/b&gt;%1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::RigBox</name>
    <message>
        <source>Rig</source>
        <translation>测量装置</translation>
    </message>
    <message>
        <source>Simulated rig</source>
        <translation>模拟测量装置</translation>
    </message>
    <message>
        <source>Tethered cameras (libgphoto2)</source>
        <translation>联机相机（libgphoto2）</translation>
    </message>
    <message>
        <source>Folder replay</source>
        <translation>文件夹回放</translation>
    </message>
    <message>
        <source>The device Capture &amp; Grade uses (setting capture/device; the CLI&apos;s --device)</source>
        <translation>“拍摄并评级”使用的设备（设置 capture/device；命令行的 --device）</translation>
    </message>
    <message>
        <source>Rescan</source>
        <translation>重新扫描</translation>
    </message>
    <message>
        <source>Detect the tethered cameras again (after plugging one in or freeing it)</source>
        <translation>重新检测联机相机（在插入或释放相机之后）</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>文件夹…</translation>
    </message>
    <message>
        <source>Choose another folder of image pairs to replay</source>
        <translation>选择另一个要回放的图像对文件夹</translation>
    </message>
    <message>
        <source>Swap left/right</source>
        <translation>交换左右</translation>
    </message>
    <message>
        <source>Exchanges the two cameras&apos; sides and remembers it for these serials</source>
        <translation>交换两台相机的左右位置，并按这些序列号记住</translation>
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
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>俯视</translation>
    </message>
    <message>
        <source>Oblique</source>
        <translation>斜视</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>侧视</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>重置</translation>
    </message>
    <message>
        <source>Link views</source>
        <translation>联动视图</translation>
    </message>
    <message>
        <source>The views of every 3D window with this on turn together (compare specimens)</source>
        <translation>所有开启此选项的三维窗口会同步旋转（用于比较试样）</translation>
    </message>
    <message>
        <source>Orthographic</source>
        <translation>正交投影</translation>
    </message>
    <message>
        <source>Height x</source>
        <translation>高度 x</translation>
    </message>
    <message>
        <source>Vertical exaggeration (1x to 100x)</source>
        <translation>垂直放大倍数（1x 至 100x）</translation>
    </message>
    <message>
        <source>Colour by height</source>
        <translation>按高度着色</translation>
    </message>
    <message>
        <source>Photo texture</source>
        <translation>照片纹理</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Colour range</source>
        <translation>颜色范围</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>自动范围</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Wrinkle ridges</source>
        <translation>皱纹脊线</translation>
    </message>
    <message>
        <source>Wrinkle valleys</source>
        <translation>皱纹谷线</translation>
    </message>
    <message>
        <source>Pills</source>
        <translation>毛球</translation>
    </message>
    <message>
        <source>Reference plane</source>
        <translation>参考平面</translation>
    </message>
    <message>
        <source>Leveling surface</source>
        <translation>调平曲面</translation>
    </message>
    <message>
        <source>Specimen boundary</source>
        <translation>试样边界</translation>
    </message>
    <message>
        <source>Colour bar</source>
        <translation>色标</translation>
    </message>
    <message>
        <source>Axes (mm)</source>
        <translation>坐标轴（mm）</translation>
    </message>
    <message>
        <source>Cross-section</source>
        <translation>截面</translation>
    </message>
    <message>
        <source>Drag a line on the surface to plot its height profile</source>
        <translation>在表面上拖出一条线以绘制其高度剖面</translation>
    </message>
    <message>
        <source>Screenshot...</source>
        <translation>截图…</translation>
    </message>
    <message>
        <source>Export surface...</source>
        <translation>导出表面…</translation>
    </message>
    <message>
        <source>Loading %p%</source>
        <translation>正在加载 %p%</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <source>(not in the folder: %1)</source>
        <translation>（不在文件夹中：%1）</translation>
    </message>
    <message>
        <source>%1 x %2 samples at %3 mm; shown every %4 (still), %5 (moving)</source>
        <translation>%1 x %2 个采样点，间距 %3 mm；静止时每 %4 个显示一个，移动时每 %5 个显示一个</translation>
    </message>
    <message>
        <source>Point the surface to read x, y and height</source>
        <translation>将指针指向表面以读取 x、y 和高度</translation>
    </message>
    <message>
        <source>x %1 mm   y %2 mm   height %3 mm</source>
        <translation>x %1 mm   y %2 mm   高度 %3 mm</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>保存截图</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Screenshot size</source>
        <translation>截图尺寸</translation>
    </message>
    <message>
        <source>Width x height in pixels:</source>
        <translation>宽 x 高（像素）：</translation>
    </message>
    <message>
        <source>Screenshot</source>
        <translation>截图</translation>
    </message>
    <message>
        <source>Export surface</source>
        <translation>导出表面</translation>
    </message>
    <message>
        <source>PLY mesh (*.ply);;STL mesh (*.stl);;Wavefront OBJ (*.obj)</source>
        <translation>PLY 网格 (*.ply);;STL 网格 (*.stl);;Wavefront OBJ (*.obj)</translation>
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
        <translation>正在用当前模型重新评级 %1（保留之前的结果）；见“任务”面板。</translation>
    </message>
</context>
</TS>
