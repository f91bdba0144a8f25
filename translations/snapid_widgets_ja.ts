<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja" sourcelanguage="en">
<context>
    <name>CameraSourceSpec</name>
    <message>
        <source>camera device %1</source>
        <translation>カメラデバイス %1</translation>
    </message>
    <message>
        <source>stream %1</source>
        <translation>ストリーム %1</translation>
    </message>
    <message>
        <source>video file %1</source>
        <translation>動画ファイル %1</translation>
    </message>
    <message>
        <source>no source</source>
        <translation>ソースなし</translation>
    </message>
</context>
<context>
    <name>FrameConversion</name>
    <message>
        <source>unsupported frame format (%1 x %2, %3 channels, depth %4)</source>
        <translation>対応していないフレーム形式です（%1 x %2、%3 チャンネル、深度 %4）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::AccuracyScale</name>
    <message>
        <source>&gt; 95 %</source>
        <translation>&gt; 95 %</translation>
    </message>
    <message>
        <source>85-95 %</source>
        <translation>85-95 %</translation>
    </message>
    <message>
        <source>70-85 % (probes)</source>
        <translation>70-85 %（探り動作）</translation>
    </message>
    <message>
        <source>≤ 70 % (probes)</source>
        <translation>≤ 70 %（探り動作）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::CameraSource</name>
    <message>
        <source>no camera source given: enter a device index, a stream URL or a video file</source>
        <translation>カメラのソースが指定されていません: デバイス番号、ストリーム URL または動画ファイルを入力してください</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::CameraView</name>
    <message>
        <source>Camera index (0), stream URL or video file</source>
        <translation>カメラ番号（0）、ストリーム URL または動画ファイル</translation>
    </message>
    <message>
        <source>A camera device index (0, 1, …), a stream URL (rtsp://, http://) or a video file</source>
        <translation>カメラデバイス番号（0, 1, …）、ストリーム URL（rtsp://, http://）または動画ファイル</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Chooses a video file</source>
        <translation>動画ファイルを選択します</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>開く(&amp;O)</translation>
    </message>
    <message>
        <source>Opens the camera, stream or video file</source>
        <translation>カメラ、ストリームまたは動画ファイルを開きます</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>閉じる</translation>
    </message>
    <message>
        <source>Closes the camera (the last picture stays)</source>
        <translation>カメラを閉じます（最後の画像は表示されたままです）</translation>
    </message>
    <message>
        <source>Snapshot</source>
        <translation>スナップショット</translation>
    </message>
    <message>
        <source>Stores the picture as the current trial&apos;s snapshot (trials/&lt;id&gt;.jpg)</source>
        <translation>画像を現在の試行のスナップショットとして保存します（trials/&lt;id&gt;.jpg）</translation>
    </message>
    <message>
        <source>Loop video files</source>
        <translation>動画ファイルをループ再生</translation>
    </message>
    <message>
        <source>Starts a video file again at its end (off: it stops on its last frame)</source>
        <translation>動画ファイルが終わると最初から再生します（オフ: 最後のフレームで止まります）</translation>
    </message>
    <message>
        <source>No camera open</source>
        <translation>カメラが開かれていません</translation>
    </message>
    <message>
        <source>Open a video file</source>
        <translation>動画ファイルを開く</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm *.mjpg);;All files (*)</source>
        <translation>動画 (*.avi *.mp4 *.mkv *.mov *.webm *.mjpg);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>No picture to store yet: open a camera first.</source>
        <translation>保存する画像がまだありません: 先にカメラを開いてください。</translation>
    </message>
    <message>
        <source>No dataset is open: the snapshot has nowhere to go.</source>
        <translation>データセットが開かれていません: スナップショットの保存先がありません。</translation>
    </message>
    <message>
        <source>No current trial: select the trial the snapshot belongs to.</source>
        <translation>現在の試行がありません: スナップショットを付ける試行を選択してください。</translation>
    </message>
    <message>
        <source>Snapshot of trial %1 stored: %2</source>
        <translation>試行 %1 のスナップショットを保存しました: %2</translation>
    </message>
    <message>
        <source>Save the camera picture</source>
        <translation>カメラ画像を保存</translation>
    </message>
    <message>
        <source>Images (*.jpg *.png)</source>
        <translation>画像 (*.jpg *.png)</translation>
    </message>
    <message>
        <source>Picture saved: %1</source>
        <translation>画像を保存しました: %1</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 に書き込めません</translation>
    </message>
    <message>
        <source>Closed</source>
        <translation>閉じています</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 を開いています…</translation>
    </message>
    <message>
        <source>%1: %2 × %3</source>
        <translation>%1: %2 × %3</translation>
    </message>
    <message>
        <source>, %1 fps</source>
        <translation>、%1 fps</translation>
    </message>
    <message>
        <source> (measured %1 fps)</source>
        <translation>（実測 %1 fps）</translation>
    </message>
    <message>
        <source>End of %1</source>
        <translation>%1 の再生終了</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::CaptureWorker</name>
    <message>
        <source>cannot open %1: no such file</source>
        <translation>%1 を開けません: ファイルがありません</translation>
    </message>
    <message>
        <source>cannot open %1</source>
        <translation>%1 を開けません</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 を開けません: %2</translation>
    </message>
    <message>
        <source>cannot read %1: %2</source>
        <translation>%1 を読み込めません: %2</translation>
    </message>
    <message>
        <source>cannot read a frame from %1</source>
        <translation>%1 からフレームを読み込めません</translation>
    </message>
    <message>
        <source>%1 stopped delivering frames</source>
        <translation>%1 からフレームが届かなくなりました</translation>
    </message>
    <message>
        <source>cannot open %1 again to loop it</source>
        <translation>ループ再生のために %1 を開き直せません</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::FtPlotWidget</name>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>Force [N]</source>
        <translation>力 [N]</translation>
    </message>
    <message>
        <source>Torque [N m]</source>
        <translation>トルク [N m]</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>No channel shown (keys 1-6 or the context menu)</source>
        <translation>表示中のチャンネルがありません（キー 1-6 またはコンテキストメニュー）</translation>
    </message>
    <message>
        <source>Select trials in the trial browser to overlay them</source>
        <translation>重ねて表示する試行を試行ブラウザで選択してください</translation>
    </message>
    <message>
        <source>t_span %1 s</source>
        <translation>t_span %1 s</translation>
    </message>
    <message>
        <source>paused · %1 s buffered</source>
        <translation>一時停止中 · %1 s をバッファ済み</translation>
    </message>
    <message>
        <source>live · %1 s window</source>
        <translation>ライブ · 表示幅 %1 s</translation>
    </message>
    <message>
        <source>unlabelled</source>
        <translation>ラベルなし</translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n trial(s), aligned at phase start</source>
        <translation>
            <numerusform>%1 · %n 試行、フェーズ開始で位置合わせ</numerusform>
        </translation>
    </message>
    <message>
        <source>Wheel: zoom time · Ctrl+wheel: zoom values · drag: zoom to a rectangle · Shift+drag: pan · double-click: autoscale · right-click: options</source>
        <translation>ホイール: 時間軸のズーム · Ctrl+ホイール: 値軸のズーム · ドラッグ: 矩形範囲にズーム · Shift+ドラッグ: パン · ダブルクリック: 自動スケール · 右クリック: オプション</translation>
    </message>
    <message>
        <source>&amp;Pause	Space</source>
        <translation>一時停止(&amp;P)	Space</translation>
    </message>
    <message>
        <source>&amp;Autoscale	A</source>
        <translation>自動スケール(&amp;A)	A</translation>
    </message>
    <message>
        <source>&amp;Overlay selected trials	O</source>
        <translation>選択した試行を重ねて表示(&amp;O)	O</translation>
    </message>
    <message>
        <source>Six &amp;strips	S</source>
        <translation>6 段に分けて表示(&amp;S)	S</translation>
    </message>
    <message>
        <source>%1 [%2]	%3</source>
        <translation>%1 [%2]	%3</translation>
    </message>
    <message>
        <source>Export &amp;PNG…</source>
        <translation>PNG をエクスポート(&amp;P)…</translation>
    </message>
    <message>
        <source>Export S&amp;VG…</source>
        <translation>SVG をエクスポート(&amp;V)…</translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation>CSV をエクスポート(&amp;C)…</translation>
    </message>
    <message>
        <source>Overlay &amp;phase</source>
        <translation>重ねて表示するフェーズ(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Channels</source>
        <translation>チャンネル(&amp;C)</translation>
    </message>
    <message>
        <source>Time &amp;window</source>
        <translation>時間幅(&amp;W)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>SnapID F/T plot</source>
        <translation>SnapID 力覚センサ (F/T) プロット</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: 書き込めません: %2</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV ファイル (*.csv)</translation>
    </message>
    <message>
        <source>SVG images (*.svg)</source>
        <translation>SVG 画像 (*.svg)</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 画像 (*.png)</translation>
    </message>
    <message>
        <source>Export the F/T plot</source>
        <translation>F/T プロットをエクスポート</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>エクスポートに失敗しました</translation>
    </message>
    <message>
        <source>%1: cannot write the file</source>
        <translation>%1: ファイルに書き込めません</translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n trial(s)</source>
        <translation>
            <numerusform>%1 · %n 試行</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>snapid::widgets::MotionPlanText</name>
    <message>
        <source>continue the insertion %1 mm in +z</source>
        <translation>+z 方向に挿入を %1 mm 続ける</translation>
    </message>
    <message>
        <source>back off %1 mm in -z to the start height</source>
        <translation>-z 方向に %1 mm 退避して開始高さに戻る</translation>
    </message>
    <message>
        <source>%1 mm in x</source>
        <translation>x 方向 %1 mm</translation>
    </message>
    <message>
        <source>correct the offset: %1</source>
        <translation>ずれを補正: %1</translation>
    </message>
    <message>
        <source>insert again %1 mm in +z</source>
        <translation>+z 方向に %1 mm 再挿入</translation>
    </message>
    <message>
        <source>%1° about z</source>
        <translation>z 軸回り %1°</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::PhaseText</name>
    <message>
        <source>assembly</source>
        <extracomment>The insertion motion of a trial (its phase key in files).</extracomment>
        <translation>嵌合</translation>
    </message>
    <message>
        <source>probe_px</source>
        <extracomment>The probing move in +x after an uncertain assembly (its phase key in files).</extracomment>
        <translation>+x 探り動作</translation>
    </message>
    <message>
        <source>probe_nx</source>
        <extracomment>The probing move in -x after an uncertain assembly (its phase key in files).</extracomment>
        <translation>−x 探り動作</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::SafetyLimitText</name>
    <message>
        <source>Workspace: x from the start pose</source>
        <translation>作業範囲: 開始姿勢からの x</translation>
    </message>
    <message>
        <source>Workspace: y from the start pose</source>
        <translation>作業範囲: 開始姿勢からの y</translation>
    </message>
    <message>
        <source>Workspace: tool rotation</source>
        <translation>作業範囲: ツールの回転</translation>
    </message>
    <message>
        <source>Workspace: height above the start pose</source>
        <translation>作業範囲: 開始姿勢より上の高さ</translation>
    </message>
    <message>
        <source>Workspace: depth below the start pose</source>
        <translation>作業範囲: 開始姿勢より下の深さ</translation>
    </message>
    <message>
        <source>Speed of free moves</source>
        <translation>自由移動の速度</translation>
    </message>
    <message>
        <source>Speed of contact moves</source>
        <translation>接触移動の速度</translation>
    </message>
    <message>
        <source>Linear acceleration</source>
        <translation>並進加速度</translation>
    </message>
    <message>
        <source>Angular speed</source>
        <translation>角速度</translation>
    </message>
    <message>
        <source>Angular acceleration</source>
        <translation>角加速度</translation>
    </message>
    <message>
        <source>Abort force |F|</source>
        <translation>中断する力 |F|</translation>
    </message>
    <message>
        <source>Abort torque |T|</source>
        <translation>中断するトルク |T|</translation>
    </message>
    <message>
        <source>Back-off after an abort</source>
        <translation>中断後の退避距離</translation>
    </message>
    <message>
        <source>Back-off speed after an abort</source>
        <translation>中断後の退避速度</translation>
    </message>
    <message>
        <source>Largest recovery shift in x</source>
        <translation>リカバリの x 方向最大移動量</translation>
    </message>
    <message>
        <source>Largest recovery turn about z</source>
        <translation>リカバリの z 軸回り最大回転量</translation>
    </message>
    <message>
        <source>Corrections of one assembly</source>
        <translation>1 回の組立での補正回数</translation>
    </message>
    <message>
        <source>Sensor watchdog</source>
        <translation>センサのウォッチドッグ</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::ScoreScatterWidget</name>
    <message>
        <source>trial %1 has no %2 phase</source>
        <translation>試行 %1 には%2フェーズがありません</translation>
    </message>
    <message>
        <source>%1 (%2 %)</source>
        <translation>%1 (%2 %)</translation>
    </message>
    <message>
        <source>No node selected</source>
        <translation>ノードが選択されていません</translation>
    </message>
    <message>
        <source>No model</source>
        <translation>モデルがありません</translation>
    </message>
    <message>
        <source>%1 · node %2 is a leaf: %3</source>
        <translation>%1 · ノード %2 は葉: %3</translation>
    </message>
    <message numerus="yes">
        <source>%1 · node %2 · split on %3: %4 vs %5 · LOO eq. (1) %6 · %n trial(s)</source>
        <translation>
            <numerusform>%1 · ノード %2 · %3 で分岐: %4 対 %5 · LOO 式 (1) %6 · %n 試行</numerusform>
        </translation>
    </message>
    <message>
        <source>Train or open a model to see its node scores</source>
        <translation>ノードの主成分得点を見るには、モデルを学習するか開いてください</translation>
    </message>
    <message>
        <source>The training dataset is needed to show its scores</source>
        <translation>主成分得点の表示には学習データセットが必要です</translation>
    </message>
    <message>
        <source>Select an internal node in the tree editor</source>
        <translation>決定木エディタで内部ノードを選択してください</translation>
    </message>
    <message>
        <source>Cannot compute the scatter: %1</source>
        <translation>散布図を計算できません: %1</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>計算中…</translation>
    </message>
    <message>
        <source>%1 (split)</source>
        <translation>%1（分岐）</translation>
    </message>
    <message>
        <source>: (%1, %2)</source>
        <translation>: (%1, %2)</translation>
    </message>
    <message>
        <source> · f = %1</source>
        <translation> · f = %1</translation>
    </message>
    <message>
        <source> · P = %1</source>
        <translation> · P = %1</translation>
    </message>
    <message>
        <source>side %1</source>
        <translation>%1 側</translation>
    </message>
    <message>
        <source>boundary f = 0</source>
        <translation>決定境界 f = 0</translation>
    </message>
    <message>
        <source>margins f = ±1</source>
        <translation>マージン f = ±1</translation>
    </message>
    <message>
        <source>support vector</source>
        <translation>サポートベクター</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>除外</translation>
    </message>
    <message>
        <source>selected</source>
        <translation>選択中</translation>
    </message>
    <message>
        <source>current trial</source>
        <translation>現在の試行</translation>
    </message>
    <message>
        <source>offset unknown</source>
        <translation>オフセット不明</translation>
    </message>
    <message>
        <source>offset dx %1 mm, dθz %2°</source>
        <translation>オフセット dx %1 mm, dθz %2°</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;state %3&lt;br&gt;PC1 %4, PC2 %5</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;%2&lt;br&gt;状態 %3&lt;br&gt;PC1 %4, PC2 %5</translation>
    </message>
    <message>
        <source>&lt;br&gt;support vector</source>
        <translation>&lt;br&gt;サポートベクター</translation>
    </message>
    <message>
        <source>&lt;br&gt;excluded</source>
        <translation>&lt;br&gt;除外</translation>
    </message>
    <message>
        <source>All six &amp;components</source>
        <translation>6 成分すべて(&amp;C)</translation>
    </message>
    <message>
        <source>Decision &amp;regions</source>
        <translation>決定領域(&amp;R)</translation>
    </message>
    <message>
        <source>C&amp;omponent</source>
        <translation>成分(&amp;O)</translation>
    </message>
    <message>
        <source>Export &amp;PNG…</source>
        <translation>PNG をエクスポート(&amp;P)…</translation>
    </message>
    <message>
        <source>Export S&amp;VG…</source>
        <translation>SVG をエクスポート(&amp;V)…</translation>
    </message>
    <message>
        <source>fPCA scores of the selected tree node. Click a point to select its trial, drag a rectangle to exclude the trials inside, double-click a small panel to open it, right-click for options and export.</source>
        <translation>選択した決定木ノードの fPCA 主成分得点です。点をクリックするとその試行を選択、矩形をドラッグすると内側の試行を除外、小さなパネルをダブルクリックすると拡大表示、右クリックでオプションとエクスポートです。</translation>
    </message>
    <message>
        <source>SnapID score scatter</source>
        <translation>SnapID 主成分得点の散布図</translation>
    </message>
    <message>
        <source>SVG images (*.svg)</source>
        <translation>SVG 画像 (*.svg)</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 画像 (*.png)</translation>
    </message>
    <message>
        <source>Export the score scatter</source>
        <translation>主成分得点の散布図をエクスポート</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>エクスポートに失敗しました</translation>
    </message>
    <message>
        <source>%1: cannot write the file</source>
        <translation>%1: ファイルに書き込めません</translation>
    </message>
    <message>
        <source>%1 · node %2 · %3: %4 vs %5</source>
        <translation>%1 · ノード %2 · %3: %4 対 %5</translation>
    </message>
    <message>
        <source>boundary P = 0.5</source>
        <translation>決定境界 P = 0.5</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::StateText</name>
    <message>
        <source>(%1) unknown state %1</source>
        <translation>(%1) 不明な状態 %1</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>(%1) %2</source>
        <translation>(%1) %2</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::SubtreeRetrainer</name>
    <message>
        <source>cancelled</source>
        <translation>キャンセルされました</translation>
    </message>
    <message>
        <source>no training data for this phase</source>
        <translation>このフェーズの学習データがありません</translation>
    </message>
    <message>
        <source>the model has no %1 tree</source>
        <translation>モデルに%1の決定木がありません</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TreeCanvas</name>
    <message>
        <source>s %1%2 · p %3</source>
        <translation>s %1%2 · p %3</translation>
    </message>
    <message>
        <source>No tree</source>
        <translation>決定木がありません</translation>
    </message>
    <message>
        <source>LOO eq. (1):</source>
        <translation>LOO 式 (1):</translation>
    </message>
    <message>
        <source>trial path</source>
        <translation>試行の経路</translation>
    </message>
    <message>
        <source>n %1</source>
        <translation>n %1</translation>
    </message>
    <message>
        <source>eq.(1) %1 %  ·  n %2</source>
        <translation>式 (1) %1 %  ·  n %2</translation>
    </message>
    <message numerus="yes">
        <source>▸ %n hidden node(s)</source>
        <translation>
            <numerusform>▸ 非表示のノード %n 個</numerusform>
        </translation>
    </message>
    <message>
        <source>under threshold: probe</source>
        <translation>しきい値未満: 探り動作</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TreeDiff</name>
    <message>
        <source>leaf</source>
        <translation>葉</translation>
    </message>
    <message>
        <source>%1: tree added</source>
        <translation>%1: 決定木を追加</translation>
    </message>
    <message>
        <source>%1: tree removed</source>
        <translation>%1: 決定木を削除</translation>
    </message>
    <message>
        <source>%1: t_span %2 s → %3 s</source>
        <translation>%1: t_span %2 s → %3 s</translation>
    </message>
    <message>
        <source>%1: added %2 (%3)</source>
        <translation>%1: %2 を追加（%3）</translation>
    </message>
    <message>
        <source> (was #%1)</source>
        <translation>（旧 #%1）</translation>
    </message>
    <message>
        <source>%1 %2: n %3 → %4</source>
        <translation>%1 %2: n %3 → %4</translation>
    </message>
    <message>
        <source>%1 %2: split %3 → %4</source>
        <translation>%1 %2: 分岐 %3 → %4</translation>
    </message>
    <message>
        <source>%1 %2: LOO eq. (1) %3 → %4</source>
        <translation>%1 %2: LOO 式 (1) %3 → %4</translation>
    </message>
    <message>
        <source>%1 %2: locked</source>
        <translation>%1 %2: ロック</translation>
    </message>
    <message>
        <source>%1 %2: unlocked</source>
        <translation>%1 %2: ロック解除</translation>
    </message>
    <message>
        <source>%1: removed %2 (%3)</source>
        <translation>%1: %2 を削除（%3）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TreeEditorWidget</name>
    <message>
        <source>node %1: %v / %m candidates (%2 nodes done)</source>
        <translation>ノード %1: 候補 %v / %m（%2 ノード完了）</translation>
    </message>
    <message>
        <source>Phase </source>
        <translation>フェーズ </translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>やり直す</translation>
    </message>
    <message>
        <source>Retrain subtree</source>
        <translation>部分木を再学習</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>ロック</translation>
    </message>
    <message>
        <source>Lock the selected node so that retraining keeps its split (Ctrl+L)</source>
        <translation>再学習で分岐が保たれるよう、選択したノードをロックします（Ctrl+L）</translation>
    </message>
    <message>
        <source>Collapse</source>
        <translation>折りたたむ</translation>
    </message>
    <message>
        <source>Hide or show the subtree under the selected node (Ctrl+K)</source>
        <translation>選択したノードの下の部分木を隠す／表示します（Ctrl+K）</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>全体表示</translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation>拡大</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>縮小</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>エクスポート…</translation>
    </message>
    <message>
        <source>Export the tree as PNG, SVG or Graphviz DOT (Ctrl+Shift+E)</source>
        <translation>決定木を PNG、SVG または Graphviz DOT でエクスポートします（Ctrl+Shift+E）</translation>
    </message>
    <message>
        <source>Node</source>
        <translation>ノード</translation>
    </message>
    <message>
        <source>Changes vs deployed</source>
        <translation>デプロイ済みとの差分</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>no training data were given with the model</source>
        <translation>モデルと一緒に学習データが渡されていません</translation>
    </message>
    <message>
        <source>the training data (%1 labelled trials) are not the %2 trials this tree was trained on</source>
        <translation>学習データ（ラベル付き試行 %1 件）が、この決定木の学習に使われた %2 試行と一致しません</translation>
    </message>
    <message>
        <source>no model</source>
        <translation>モデルがありません</translation>
    </message>
    <message>
        <source>Split #%1 on %2</source>
        <translation>#%1 を %2 で分岐</translation>
    </message>
    <message>
        <source>Move state %1 at #%2 (%3)</source>
        <translation>#%2 で状態 %1 を移動（%3）</translation>
    </message>
    <message>
        <source>Retrain subtree #%1 %2</source>
        <translation>部分木 #%1 %2 を再学習</translation>
    </message>
    <message>
        <source>Cannot retrain: %1.</source>
        <translation>再学習できません: %1。</translation>
    </message>
    <message>
        <source>no training data</source>
        <translation>学習データがありません</translation>
    </message>
    <message>
        <source>starting…</source>
        <translation>開始しています…</translation>
    </message>
    <message>
        <source>Retraining: %1</source>
        <translation>再学習中: %1</translation>
    </message>
    <message>
        <source>%1: cancelled</source>
        <translation>%1: キャンセルされました</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 に失敗しました: %2</translation>
    </message>
    <message>
        <source>%1: discarded, the model changed while it ran</source>
        <translation>%1: 実行中にモデルが変更されたため破棄しました</translation>
    </message>
    <message>
        <source>%1: done</source>
        <translation>%1: 完了</translation>
    </message>
    <message>
        <source>Lock #%1</source>
        <translation>#%1 をロック</translation>
    </message>
    <message>
        <source>Unlock #%1</source>
        <translation>#%1 のロックを解除</translation>
    </message>
    <message>
        <source>Collapse #%1</source>
        <translation>#%1 を折りたたむ</translation>
    </message>
    <message>
        <source>Expand #%1</source>
        <translation>#%1 を展開</translation>
    </message>
    <message>
        <source>This model has no %1 tree.</source>
        <translation>このモデルには%1の決定木がありません。</translation>
    </message>
    <message>
        <source>No model loaded. Train or open a model to see its trees.</source>
        <translation>モデルが読み込まれていません。決定木を見るには、モデルを学習するか開いてください。</translation>
    </message>
    <message>
        <source>%1 tree · t_span %2 s · %3 nodes, %4 splits</source>
        <translation>%1の決定木 · t_span %2 s · ノード %3 個、分岐 %4 個</translation>
    </message>
    <message>
        <source>No model.</source>
        <translation>モデルがありません。</translation>
    </message>
    <message>
        <source>No deployed model to compare with.</source>
        <translation>比較するデプロイ済みモデルがありません。</translation>
    </message>
    <message>
        <source>The trees are the same as the deployed model&apos;s.</source>
        <translation>決定木はデプロイ済みモデルと同じです。</translation>
    </message>
    <message numerus="yes">
        <source>%n change(s) against the deployed model:</source>
        <translation>
            <numerusform>デプロイ済みモデルに対する変更 %n 件:</numerusform>
        </translation>
    </message>
    <message>
        <source>Trial: %1</source>
        <translation>試行: %1</translation>
    </message>
    <message>
        <source> (assembly uncertain: probed %1, assembly said %2)</source>
        <translation>（嵌合の判定が不確か: %1を実施、嵌合での判定は %2）</translation>
    </message>
    <message>
        <source> (assembly uncertain, no probing)</source>
        <translation>（嵌合の判定が不確か、探り動作なし）</translation>
    </message>
    <message>
        <source>Retraining off: %1.</source>
        <translation>再学習は使えません: %1。</translation>
    </message>
    <message>
        <source>● edited</source>
        <translation>● 編集済み</translation>
    </message>
    <message>
        <source>The trees were edited since the model was opened or deployed</source>
        <translation>モデルを開いた後、またはデプロイした後に決定木が編集されています</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>変更なし</translation>
    </message>
    <message>
        <source>%1: no model to export</source>
        <translation>%1: エクスポートするモデルがありません</translation>
    </message>
    <message>
        <source>SnapID %1 tree</source>
        <translation>SnapID %1の決定木</translation>
    </message>
    <message>
        <source>Export tree</source>
        <translation>決定木をエクスポート</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg);;Graphviz DOT, all trees (*.dot)</source>
        <translation>PNG 画像 (*.png);;SVG 図 (*.svg);;Graphviz DOT、すべての決定木 (*.dot)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
    <message>
        <source>Grow the selected node&apos;s subtree again (Ctrl+T); locked nodes keep their split</source>
        <translation>選択したノードの部分木を成長させ直します（Ctrl+T）。ロックしたノードは分岐を保ちます</translation>
    </message>
    <message>
        <source>Undo: %1 (Edit &gt; Undo while the tree editor has the focus)</source>
        <translation>元に戻す: %1（ツリーエディタにフォーカスがあるとき 編集 &gt; 元に戻す）</translation>
    </message>
    <message>
        <source>Nothing to undo</source>
        <translation>元に戻す操作はありません</translation>
    </message>
    <message>
        <source>Redo: %1 (Edit &gt; Redo while the tree editor has the focus)</source>
        <translation>やり直す: %1（ツリーエディタにフォーカスがあるとき 編集 &gt; やり直す）</translation>
    </message>
    <message>
        <source>Nothing to redo</source>
        <translation>やり直す操作はありません</translation>
    </message>
    <message>
        <source>Trial %1: %2</source>
        <translation>試行 %1: %2</translation>
    </message>
    <message>
        <source>both directions</source>
        <translation>両方向</translation>
    </message>
    <message>
        <source>%1: done, the trees recalibrated on %2 folds</source>
        <translation>%1: 完了、木を %2 分割で再較正しました</translation>
    </message>
    <message>
        <source>%1: done; the calibration describes the tree before the edit (%2)</source>
        <translation>%1: 完了。較正は編集前の木のものです (%2)</translation>
    </message>
    <message>
        <source>recalibrating on %1 folds…</source>
        <translation>%1 分割で再較正中…</translation>
    </message>
    <message>
        <source>Scale the tree to the view, never below legible text: a larger tree scrolls (Ctrl+0). Ctrl+wheel zooms; drag empty space to move the tree</source>
        <translation>決定木をビューに合わせて拡大縮小します。文字が読めなくなるほどは縮小せず、大きな木はスクロールします（Ctrl+0）。Ctrl+ホイールでズーム、空いた所をドラッグすると木が動きます</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TreeNodeInspector</name>
    <message>
        <source>Rank</source>
        <translation>順位</translation>
    </message>
    <message>
        <source>Comp.</source>
        <translation>成分</translation>
    </message>
    <message>
        <source>C (+)</source>
        <translation>C (+)</translation>
    </message>
    <message>
        <source>Rest (−)</source>
        <translation>残り (−)</translation>
    </message>
    <message>
        <source>eq. (1)</source>
        <translation>式 (1)</translation>
    </message>
    <message>
        <source>Balanced</source>
        <translation>バランス精度</translation>
    </message>
    <message>
        <source>Use this split</source>
        <translation>この分岐を使う</translation>
    </message>
    <message>
        <source>Rebuild this node&apos;s subtree with the selected candidate split</source>
        <translation>選択した分岐候補で、このノードの部分木を作り直します</translation>
    </message>
    <message>
        <source>Keep the component, move the chosen state to the other child, rebuild below</source>
        <translation>成分はそのままに、選んだ状態をもう一方の子へ移し、その下を作り直します</translation>
    </message>
    <message>
        <source>Retrain subtree</source>
        <translation>部分木を再学習</translation>
    </message>
    <message>
        <source>Grow this node&apos;s subtree again from the training data; locked nodes keep their split</source>
        <translation>このノードの部分木を学習データから成長させ直します。ロックしたノードは分岐を保ちます</translation>
    </message>
    <message>
        <source>Lock</source>
        <translation>ロック</translation>
    </message>
    <message>
        <source>Retraining keeps this node&apos;s split</source>
        <translation>再学習してもこのノードの分岐を保ちます</translation>
    </message>
    <message>
        <source>Collapse</source>
        <translation>折りたたむ</translation>
    </message>
    <message>
        <source>Hide the subtree under this node in the drawing (the model does not change)</source>
        <translation>図の中でこのノードの下の部分木を隠します（モデルは変わりません）</translation>
    </message>
    <message>
        <source>Ranked candidate splits (component × bipartition, eq. (1) of the selection scheme)</source>
        <translation>分岐候補の順位（成分 × 2 分割、選択方式の式 (1)）</translation>
    </message>
    <message>
        <source>No node selected</source>
        <translation>ノードが選択されていません</translation>
    </message>
    <message>
        <source>Click a node of the tree to inspect it.</source>
        <translation>決定木のノードをクリックすると、その詳細を表示します。</translation>
    </message>
    <message>
        <source>Leaf #%1 (%2)</source>
        <translation>葉 #%1（%2）</translation>
    </message>
    <message>
        <source>State %1&lt;br&gt;%2 training trials reach it.</source>
        <translation>状態 %1&lt;br&gt;学習試行 %2 件がここに到達します。</translation>
    </message>
    <message>
        <source>Node #%1 (%2): %3</source>
        <translation>ノード #%1（%2）: %3</translation>
    </message>
    <message>
        <source>Split %1&lt;br&gt;LOO eq. (1) &lt;b style=&quot;color:%2&quot;&gt;%3 %&lt;/b&gt;, LOO balanced %4 %, selection eq. (1) %5 %&lt;br&gt;%6 training trials</source>
        <translation>分岐 %1&lt;br&gt;LOO 式 (1) &lt;b style=&quot;color:%2&quot;&gt;%3 %&lt;/b&gt;、LOO バランス精度 %4 %、選択時の式 (1) %5 %&lt;br&gt;学習試行 %6 件</translation>
    </message>
    <message>
        <source>No training data were given with this model: only lock and collapse are available.</source>
        <translation>このモデルには学習データが渡されていません: ロックと折りたたみだけが使えます。</translation>
    </message>
    <message>
        <source>A retraining is running; edits wait until it ends.</source>
        <translation>再学習を実行中です。編集は終了するまで待機します。</translation>
    </message>
    <message>
        <source>Ranked candidate splits</source>
        <translation>分岐候補の順位</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>移す</translation>
    </message>
    <message>
        <source>The state to move to the other side of the split: C (+) or the rest (−)</source>
        <translation>分岐の反対側（C (+) または残り (−)）へ移す状態</translation>
    </message>
    <message>
        <source>state %1 → rest (−)</source>
        <translation>状態 %1 → 残り (−)</translation>
    </message>
    <message>
        <source>state %1 → C (+)</source>
        <translation>状態 %1 → C (+)</translation>
    </message>
    <message>
        <source>%1 ✓</source>
        <translation>%1 ✓</translation>
    </message>
    <message>
        <source>Rank %1: %2, C (+) %3 | rest (−) %4
eq. (1) %5 · balanced %6</source>
        <translation>順位 %1: %2、C (+) %3 | 残り (−) %4
式 (1) %5 · バランス精度 %6</translation>
    </message>
    <message>
        <source>The node&apos;s current split.</source>
        <translation>このノードの現在の分岐です。</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TrialBrowserWidget</name>
    <message>
        <source>Filter trials (id or outcome)</source>
        <translation>試行を絞り込む（ID または結果）</translation>
    </message>
    <message>
        <source>Shows the trials whose id or outcome contains this text</source>
        <translation>ID または結果にこの文字列を含む試行を表示します</translation>
    </message>
    <message>
        <source>Shows the trials of one state only</source>
        <translation>1 つの状態の試行だけを表示します</translation>
    </message>
    <message>
        <source>All states</source>
        <translation>すべての状態</translation>
    </message>
    <message>
        <source>Unlabelled</source>
        <translation>ラベルなし</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>dx &gt; 0</source>
        <translation>dx &gt; 0</translation>
    </message>
    <message>
        <source>dx &lt; 0</source>
        <translation>dx &lt; 0</translation>
    </message>
    <message>
        <source>dθz &gt; 0</source>
        <translation>dθz &gt; 0</translation>
    </message>
    <message>
        <source>dθz &lt; 0</source>
        <translation>dθz &lt; 0</translation>
    </message>
    <message>
        <source>dx &gt; 0, dθz &gt; 0</source>
        <translation>dx &gt; 0, dθz &gt; 0</translation>
    </message>
    <message>
        <source>dx &gt; 0, dθz &lt; 0</source>
        <translation>dx &gt; 0, dθz &lt; 0</translation>
    </message>
    <message>
        <source>dx &lt; 0, dθz &gt; 0</source>
        <translation>dx &lt; 0, dθz &gt; 0</translation>
    </message>
    <message>
        <source>dx &lt; 0, dθz &lt; 0</source>
        <translation>dx &lt; 0, dθz &lt; 0</translation>
    </message>
    <message>
        <source>(%1) %2</source>
        <translation>(%1) %2</translation>
    </message>
    <message>
        <source>E&amp;xclude from training</source>
        <translation>学習から除外(&amp;X)</translation>
    </message>
    <message>
        <source>Excludes the selected trials from training (undoable)</source>
        <translation>選択した試行を学習から除外します（元に戻せます）</translation>
    </message>
    <message>
        <source>&amp;Include in training</source>
        <translation>学習に含める(&amp;I)</translation>
    </message>
    <message>
        <source>Includes the selected excluded trials again (undoable)</source>
        <translation>選択した除外済みの試行を再び学習に含めます（元に戻せます）</translation>
    </message>
    <message>
        <source>%1 of %2 trials</source>
        <translation>%1 / %2 試行</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TrialSnapshotPreview</name>
    <message>
        <source>No trial selected</source>
        <translation>試行が選択されていません</translation>
    </message>
    <message>
        <source>Camera snapshot of %1</source>
        <translation>%1 のカメラスナップショット</translation>
    </message>
    <message>
        <source>Loading the snapshot of %1…</source>
        <translation>%1 のスナップショットを読み込んでいます…</translation>
    </message>
    <message>
        <source>No camera snapshot for %1</source>
        <translation>%1 のカメラスナップショットはありません</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TrialSnapshotWriter</name>
    <message>
        <source>cannot store a snapshot for trial &apos;%1&apos;: not a valid trial id ([A-Za-z0-9_.-]+)</source>
        <translation>試行 &apos;%1&apos; のスナップショットを保存できません: 有効な試行 ID ではありません（[A-Za-z0-9_.-]+）</translation>
    </message>
    <message>
        <source>cannot write %1: there is no image (no frame yet)</source>
        <translation>%1 に書き込めません: 画像がありません（まだフレームが届いていません）</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 に書き込めません: %2</translation>
    </message>
    <message>
        <source>cannot write %1: cannot create its folder (%2)</source>
        <translation>%1 に書き込めません: フォルダを作成できません（%2）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::TrialTableModel</name>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <source>failure</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>Trial %1 is excluded from training</source>
        <translation>試行 %1 は学習から除外されています</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>試行</translation>
    </message>
    <message>
        <source>dx (mm)</source>
        <translation>dx (mm)</translation>
    </message>
    <message>
        <source>dθz (°)</source>
        <translation>dθz (°)</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状態</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>結果</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::ViewExport</name>
    <message>
        <source>nothing to export (empty size)</source>
        <translation>エクスポートするものがありません（サイズが空です）</translation>
    </message>
    <message>
        <source>cannot write the SVG file</source>
        <translation>SVG ファイルに書き込めません</translation>
    </message>
    <message>
        <source>unknown image format &apos;%1&apos; (use .png or .svg)</source>
        <translation>不明な画像形式 &apos;%1&apos; です（.png または .svg を使ってください）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::partviewer::OverlayLabels</name>
    <message>
        <source>free</source>
        <translation>非接触</translation>
    </message>
    <message>
        <source>entering</source>
        <translation>乗り上げ</translation>
    </message>
    <message>
        <source>sliding</source>
        <translation>摺動</translation>
    </message>
    <message>
        <source>releasing</source>
        <translation>乗り越え（スナップ）</translation>
    </message>
    <message>
        <source>latched</source>
        <translation>係止</translation>
    </message>
    <message>
        <source>on-rim</source>
        <translation>リム上（噛み込み）</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::partviewer::PartViewerGlView</name>
    <message>
        <source>hook %1</source>
        <translation>フック %1</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is available; the 3-D view needs 3.3 (core profile).</source>
        <translation>OpenGL %1.%2 が利用できますが、3D ビューには 3.3（コアプロファイル）が必要です。</translation>
    </message>
    <message>
        <source>The 3-D view&apos;s shaders do not compile here: %1</source>
        <translation>この環境では 3D ビューのシェーダをコンパイルできません: %1</translation>
    </message>
    <message>
        <source>|F| = %1 N</source>
        <translation>|F| = %1 N</translation>
    </message>
    <message>
        <source>The 3-D view&apos;s render thread cannot use OpenGL on this display.</source>
        <translation>このディスプレイでは 3D ビューの描画スレッドが OpenGL を使えません。</translation>
    </message>
</context>
<context>
    <name>snapid::widgets::partviewer::PartViewerWidget</name>
    <message>
        <source>OpenGL is switched off (setting views/partviewer/disableOpenGl or SNAPID_NO_OPENGL).</source>
        <translation>OpenGL は無効になっています（設定 views/partviewer/disableOpenGl または SNAPID_NO_OPENGL）。</translation>
    </message>
    <message>
        <source>No OpenGL context can be had on this display (platform &quot;%1&quot;): a remote desktop, a virtual display without OpenGL or the offscreen platform.</source>
        <translation>このディスプレイでは OpenGL コンテキストを取得できません（プラットフォーム &quot;%1&quot;）: リモートデスクトップ、OpenGL のない仮想ディスプレイ、または offscreen プラットフォームです。</translation>
    </message>
    <message>
        <source>An OpenGL context exists but cannot be used on this display (platform &quot;%1&quot;).</source>
        <translation>OpenGL コンテキストはありますが、このディスプレイでは使用できません（プラットフォーム &quot;%1&quot;）。</translation>
    </message>
    <message>
        <source>This display offers OpenGL %1.%2; the 3-D view needs OpenGL 3.3 (core profile).</source>
        <translation>このディスプレイの OpenGL は %1.%2 です。3D ビューには OpenGL 3.3（コアプロファイル）が必要です。</translation>
    </message>
    <message>
        <source>Live trial (selected: %1)</source>
        <translation>ライブ試行（選択中: %1）</translation>
    </message>
    <message>
        <source>Trial %1: dx = %2 mm, dθz = %3°</source>
        <translation>試行 %1: dx = %2 mm, dθz = %3°</translation>
    </message>
    <message>
        <source>Trial %1: offset unknown</source>
        <translation>試行 %1: オフセット不明</translation>
    </message>
    <message>
        <source>Ghost of the nominal start pose</source>
        <translation>公称開始姿勢のゴースト表示</translation>
    </message>
    <message>
        <source>Recovery path</source>
        <translation>回復動作の経路</translation>
    </message>
    <message>
        <source>Measured force</source>
        <translation>計測した力</translation>
    </message>
    <message>
        <source>Hook contact states</source>
        <translation>フックの接触状態</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>座標軸</translation>
    </message>
    <message>
        <source>Floor grid</source>
        <translation>床のグリッド</translation>
    </message>
    <message>
        <source>Fit all</source>
        <translation>全体表示</translation>
    </message>
    <message>
        <source>Front view</source>
        <translation>正面ビュー</translation>
    </message>
    <message>
        <source>Side view</source>
        <translation>側面ビュー</translation>
    </message>
    <message>
        <source>Top view</source>
        <translation>上面ビュー</translation>
    </message>
    <message>
        <source>Isometric view</source>
        <translation>等角ビュー</translation>
    </message>
    <message>
        <source>Parts close-up</source>
        <translation>部品のクローズアップ</translation>
    </message>
    <message>
        <source>&lt;b&gt;3-D view unavailable&lt;/b&gt;&lt;br&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;The rest of SnapID Studio works as usual; run the Studio on a display with OpenGL 3.3 to see the robot and the parts.</source>
        <translation>&lt;b&gt;3D ビューは使用できません&lt;/b&gt;&lt;br&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;SnapID Studio のほかの機能は通常どおり使えます。ロボットと部品を見るには、OpenGL 3.3 を使えるディスプレイで Studio を実行してください。</translation>
    </message>
</context>
</TS>
