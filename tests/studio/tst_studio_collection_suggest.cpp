// SPDX-License-Identifier: Apache-2.0
// "Suggest more" on the collection wizard's Plan page lists each suggested offset with why it is
// suggested (issue 16): on a project whose model decides one trial of its dataset wrongly, the
// list holds the offsets the core ranks, best first, with the core's reasons, in English the words
// `snapid suggest` prints, in Japanese their catalogue translation, the wrong trial named; the
// wizard stays beside the live views, within the screen, the list and the preview apart and every
// reason whole (run at 1600x1000 and 1280x800, see collection.cmake). The grid project's dataset
// holds no campaign.json: Suggest more keeps "A new dataset", the continue choice disabled with
// the reason beside it, and the wizard goes on. SNAPID_SCREENSHOT_DIR set: the wizard is saved
// there (studio-collection-suggest-WxH-LANG.png).
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "CoreMessageText.h"
#include "StudioTranslations.h"
#include "workflows/collection/CollectionPlanPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/OffsetPlaneWidget.h"

#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/OffsetSuggestion.h"
#include "project/Project.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include <algorithm>

using snapid::studio::CollectionPlanPage;
using snapid::studio::CollectionWizard;
using snapid::test::child;
using snapid::test::rectText;

namespace {

enum Column { Dx, DthetaZ, Why }; // the list's columns

bool containsJapanese(const QString& text) {
    return std::any_of(text.begin(), text.end(), [](QChar c) {
        const char16_t u = c.unicode();
        return (u >= 0x3040 && u <= 0x30ff) || (u >= 0x4e00 && u <= 0x9fff); // kana, CJK ideographs
    });
}

/// The trained 9 x 9 grid project with the trial at dx 1 mm, dθz 0 relabelled after training:
/// the model decides it wrongly, so the offsets around it are the most worth collecting. Its id.
std::string createProjectWithAWrongTrial(const QString& folder) {
    snapid::test::createTrainedGridProject(folder.toStdString(), "suggest");
    const auto project = snapid::project::Project::open(folder.toStdString());
    snapid::Dataset dataset = project.loadActiveDataset();
    const auto trial = std::find_if(dataset.trials.begin(), dataset.trials.end(), [](const snapid::Trial& t) {
        return t.offset && t.offset->dx_mm == 1.0 && t.offset->dtheta_z_deg == 0.0;
    });
    if (trial == dataset.trials.end() || !trial->state) return {};
    trial->state = *trial->state == 2 ? 3 : 2;
    project.saveDataset(dataset, "train");
    return trial->id;
}

/// The suggestions the core makes for the project (the page's count), as `snapid suggest` does.
std::vector<snapid::SuggestedOffset> coreSuggestions(const QString& folder, int count) {
    const auto project = snapid::project::Project::open(folder.toStdString());
    snapid::OffsetSuggestionSettings settings;
    settings.count = count;
    return snapid::suggestOffsets(snapid::loadModel(project.modelFile("v1")), project.loadActiveDataset(), settings);
}

/// Empty when every reason of `table` is whole in its cell (its wrapped lines within the row) and
/// at least two rows show at once; else what is cut.
QString cutReasons(const QTableWidget& table) {
    QStringList problems;
    const int rows = table.viewport()->height() / std::max(1, table.rowHeight(0));
    if (rows < 2) problems << QStringLiteral("%1 row(s) in view (%2 px)").arg(rows).arg(table.viewport()->height());
    const int width = table.columnWidth(Why);
    for (int row = 0; row < table.rowCount(); ++row) {
        const QString text = table.item(row, Why)->text();
        const QRect needed = table.fontMetrics().boundingRect(QRect(0, 0, width - 8, 10000), Qt::TextWordWrap, text);
        if (needed.height() > table.rowHeight(row) || needed.width() > width)
            problems << QStringLiteral("row %1 is %2x%3 px, its reason needs %4x%5: %6")
                            .arg(row)
                            .arg(width)
                            .arg(table.rowHeight(row))
                            .arg(needed.width())
                            .arg(needed.height())
                            .arg(text);
    }
    return problems.join(QLatin1Char('\n'));
}

/// With SNAPID_SCREENSHOT_DIR set, the wizard as studio-collection-suggest-WxH-LANG.png there.
void screenshot(snapid::studio::MainWindow& window, CollectionWizard& wizard, const QString& language) {
    const QString shots = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
    if (shots.isEmpty()) return;
    QTest::qWait(300); // the views repaint
    const QSize screen = window.screen()->size();
    wizard.grab().save(QStringLiteral("%1/studio-collection-suggest-%2x%3-%4.png")
                           .arg(shots)
                           .arg(screen.width())
                           .arg(screen.height())
                           .arg(language));
}

} // namespace

class TestStudioCollectionSuggest : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _dir;

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_collection_suggest"));
        QVERIFY(_dir.isValid());
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    void eachSuggestedOffsetIsListedWithWhy_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("ja") << QStringLiteral("ja");
    }

    void eachSuggestedOffsetIsListedWithWhy() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        if (language != QLatin1String("en")) QVERIFY(!translations.install(QLocale(language)).isEmpty());
        const QString folder = _dir.filePath(language);
        const std::string wrongTrial = createProjectWithAWrongTrial(folder);
        QVERIFY(!wrongTrial.empty());
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QTest::qWait(200); // the default layout's sizes
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));

        auto* source = child<QComboBox>(wizard, "collectionPlanSource");
        source->setCurrentIndex(source->findData(CollectionPlanPage::Suggest));
        snapid::test::click(child<QPushButton>(wizard, "suggestButton"));
        auto* table = child<QTableWidget>(wizard, "suggestedOffsets");
        QVERIFY2(table, "no list of the suggested offsets");
        QTRY_VERIFY_WITH_TIMEOUT(table->isVisible() && table->rowCount() > 0, 30000);

        // The core's offsets in its order, each with its reason: the CLI's words in English.
        const auto expected = coreSuggestions(folder, child<QSpinBox>(wizard, "suggestCount")->value());
        QCOMPARE(table->rowCount(), int(expected.size()));
        const auto* page = child<CollectionPlanPage>(wizard, "collectionPlanPage");
        QCOMPARE(int(page->patterns().size()), table->rowCount());
        QStringList reasons;
        for (int row = 0; row < table->rowCount(); ++row) reasons << table->item(row, Why)->text();
        for (int row = 0; row < table->rowCount(); ++row) {
            const snapid::SuggestedOffset& s = expected[std::size_t(row)];
            QCOMPARE(table->item(row, Dx)->text(), QString::number(s.offset.dx_mm, 'f', 2));
            QCOMPARE(table->item(row, DthetaZ)->text(), QString::number(s.offset.dtheta_z_deg, 'f', 2));
            QCOMPARE(page->patterns()[std::size_t(row)].dx_mm, s.offset.dx_mm);
            const QString english = QString::fromStdString(s.reason);
            QCOMPARE(reasons[row], snapid::studio::coreMessageText(s.reason));
            QCOMPARE(table->item(row, Why)->toolTip(), reasons[row]);
            if (language == QLatin1String("en")) {
                QCOMPARE(reasons[row], english);
            } else {
                QVERIFY2(containsJapanese(reasons[row]), qPrintable(reasons[row]));
                for (const char* word : {"unsure", "margin", "wrong", "disagree", "boundary", "sparse", "steps"})
                    QVERIFY2(!reasons[row].contains(QLatin1String(word)), qPrintable(reasons[row]));
            }
        }
        // The wrongly decided trial is named, flagged (wrong: 誤り in Japanese).
        const QString id = QString::fromStdString(wrongTrial);
        const QStringList naming = reasons.filter(id);
        QVERIFY2(!naming.isEmpty(), qPrintable(id + QStringLiteral(" not in:\n") + reasons.join('\n')));
        if (language == QLatin1String("en"))
            QVERIFY2(naming.front().contains(QRegularExpression(id + QStringLiteral(R"( \(margin \d\.\d\d, wrong)"))),
                     qPrintable(naming.front()));

        // Legible: the wizard still beside the live views and within the screen, the list apart
        // from the preview and the summary, every reason whole.
        QTest::qWait(100); // the layout takes the list
        QVERIFY2(snapid::test::placementProblems(*window, *wizard).isEmpty(),
                 qPrintable(snapid::test::placementProblems(*window, *wizard)));
        const auto area = [&](const QWidget* w) { return QRect(w->mapTo(wizard, QPoint(0, 0)), w->size()); };
        const QRect list = area(table);
        for (const QWidget* other : std::initializer_list<const QWidget*>{
                 child<snapid::studio::OffsetPlaneWidget>(wizard, "planPreview"), child<QLabel>(wizard, "collectionPlanSummary")}) {
            QVERIFY2(!list.intersects(area(other)), qPrintable(rectText(list) + QStringLiteral(" meets ") + rectText(area(other))));
            QVERIFY2(area(other).height() >= other->minimumSizeHint().height(), qPrintable(other->objectName()));
        }
        QVERIFY2(QRect(QPoint(0, 0), wizard->size()).contains(list), qPrintable(rectText(list)));
        QVERIFY2(cutReasons(*table).isEmpty(), qPrintable(cutReasons(*table)));

        screenshot(*window, *wizard, language);
    }

    void aDatasetWithoutCampaignIsNotOfferedToContinue_data() { eachSuggestedOffsetIsListedWithWhy_data(); }

    /// The trained grid project's dataset holds no campaign.json (no campaign wrote it): "Suggest
    /// more" keeps "A new dataset", the continue choice is disabled with the reason beside it (the
    /// core's, in the UI language), and the wizard goes on to the cell check.
    void aDatasetWithoutCampaignIsNotOfferedToContinue() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        if (language != QLatin1String("en")) QVERIFY(!translations.install(QLocale(language)).isEmpty());
        const QString folder = _dir.filePath(QStringLiteral("plain-") + language);
        snapid::test::createTrainedGridProject(folder.toStdString(), "suggest");
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));

        auto* source = child<QComboBox>(wizard, "collectionPlanSource");
        source->setCurrentIndex(source->findData(CollectionPlanPage::Suggest));
        auto* newDataset = child<QRadioButton>(wizard, "collectionNewDataset");
        auto* continueDataset = child<QRadioButton>(wizard, "collectionContinueDataset");
        QVERIFY(newDataset->isChecked());
        QVERIFY(!continueDataset->isChecked());
        QVERIFY(!continueDataset->isEnabled());
        QVERIFY(child<QLineEdit>(wizard, "collectionDatasetName")->isEnabled());

        // Why, beside the choice and in its tooltip: the core's reason in the UI language.
        const std::string active = window->project()->activeDataset();
        const std::string english = window->project()->datasetFolder(active).string() + ": holds no campaign.json to append to";
        const QString reason = snapid::studio::coreMessageText(english);
        const auto* note = child<QLabel>(wizard, "collectionContinueNote");
        QVERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QString::fromStdString(active)) && note->text().contains(reason), qPrintable(note->text()));
        QVERIFY2(continueDataset->toolTip().contains(reason), qPrintable(continueDataset->toolTip()));
        if (language == QLatin1String("en")) {
            QCOMPARE(reason, QString::fromStdString(english));
        } else {
            QVERIFY2(containsJapanese(reason) && !reason.contains(QLatin1String("holds no")), qPrintable(reason));
            QVERIFY2(containsJapanese(note->text()), qPrintable(note->text()));
        }

        // The wizard goes on: the suggestions into a new dataset, then the cell check.
        snapid::test::click(child<QPushButton>(wizard, "suggestButton"));
        QTRY_VERIFY_WITH_TIMEOUT(!child<CollectionPlanPage>(wizard, "collectionPlanPage")->patterns().empty(), 30000);
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled());
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));
    }
};

QTEST_MAIN(TestStudioCollectionSuggest)
#include "tst_studio_collection_suggest.moc"
