// SPDX-License-Identifier: Apache-2.0
// Number fields that never replace what the user typed: a QSpinBox or QDoubleSpinBox whose entry
// keeps every character (a plain spin box drops the ones that cannot make a number in range, so
// "9.5" in a ±4 field became 0.50 and "abc99" 9), is drawn in red with the reason as its tooltip
// while it is not a number in range (its own tooltip back once it is), and keeps it on focus out
// and Enter (and when hidden or the window loses activation) instead of falling back to the last value. value() is the last valid entry; the owner
// refuses to go on while hasAcceptableInput() is false, saying entryProblem().
#pragma once

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFocusEvent>
#include <QHideEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QShowEvent>
#include <QSignalBlocker>
#include <QSpinBox>

namespace snapid::studio {

template <class Base>
class CheckedSpinBox : public Base {
public:
    explicit CheckedSpinBox(QWidget* parent = nullptr) : Base(parent) {
        QObject::connect(this->lineEdit(), &QLineEdit::textChanged, this, [this] { showValidity(); });
    }

    /// The field's range as the user reads it, e.g. "-4.00 to 4.00 mm".
    QString rangeText() const {
        return QCoreApplication::translate("snapid::studio::CheckedSpinBox", "%1 to %2%3")
            .arg(this->textFromValue(this->minimum()), this->textFromValue(this->maximum()), this->suffix());
    }
    /// Why the entry is refused (empty while it is a number in range).
    QString entryProblem() const {
        if (this->hasAcceptableInput()) return {};
        return QCoreApplication::translate("snapid::studio::CheckedSpinBox", "“%1” is not a number from %2.")
            .arg(this->cleanText(), rangeText());
    }
    /// The edit the user types in (its textChanged follows every keystroke).
    QLineEdit* entry() const { return this->lineEdit(); }

    QValidator::State validate(QString& text, int& pos) const override {
        // Never Invalid: a character that cannot make a number in range stays, shown as refused.
        return Base::validate(text, pos) == QValidator::Acceptable ? QValidator::Acceptable : QValidator::Intermediate;
    }
    void fixup(QString&) const override {} // what the user typed is not replaced by another number

protected:
    void focusOutEvent(QFocusEvent* event) override {
        if (this->hasAcceptableInput()) {
            Base::focusOutEvent(event);
            return;
        }
        QCoreApplication::sendEvent(this->lineEdit(), event); // the entry loses focus, its text stays
        QWidget::focusOutEvent(event);
        showValidity();
    }
    void keyPressEvent(QKeyEvent* event) override {
        const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
        if (enter && !this->hasAcceptableInput()) {
            showValidity();
            event->accept();
            return;
        }
        Base::keyPressEvent(event);
    }
    void changeEvent(QEvent* event) override {
        // Leaving the window would take the last value back into a refused entry.
        if (event->type() == QEvent::ActivationChange && !this->hasAcceptableInput()) {
            QWidget::changeEvent(event);
            return;
        }
        Base::changeEvent(event);
    }
    void hideEvent(QHideEvent* event) override {
        // A wizard hides and shows its page when the page's size changes: the entry stays as typed.
        if (!this->hasAcceptableInput()) {
            QWidget::hideEvent(event);
            return;
        }
        Base::hideEvent(event);
    }
    void showEvent(QShowEvent* event) override {
        const QString typed = this->lineEdit()->text();
        const int cursor = this->lineEdit()->cursorPosition();
        Base::showEvent(event); // rewrites the entry from value()
        if (this->lineEdit()->text() != typed && !typed.isEmpty()) {
            const QSignalBlocker quiet(this->lineEdit()); // the same entry again, no new edit
            this->lineEdit()->setText(typed);
            this->lineEdit()->setCursorPosition(cursor);
        }
        showValidity();
    }

private:
    void showValidity() {
        const QString problem = entryProblem();
        QPalette palette = this->lineEdit()->palette();
        palette.setColor(QPalette::Text, problem.isEmpty() ? this->palette().color(QPalette::Text) : QColor(0xc0, 0x00, 0x00));
        this->lineEdit()->setPalette(palette);
        if (!problem.isEmpty()) {
            if (!_refused) _toolTip = this->toolTip();
            _refused = true;
            this->setToolTip(problem);
        } else if (_refused) {
            _refused = false;
            this->setToolTip(_toolTip);
        }
    }

    bool _refused = false;
    QString _toolTip; // the owner's, shown again once the entry is valid
};

using CheckedDoubleSpinBox = CheckedSpinBox<QDoubleSpinBox>;
using CheckedIntSpinBox = CheckedSpinBox<QSpinBox>;

/// `box` with its range written beside it, for a form row.
template <class Box>
QWidget* withRangeLabel(CheckedSpinBox<Box>* box) {
    auto* row = new QWidget;
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(box, 1);
    auto* range = new QLabel(box->rangeText(), row);
    range->setObjectName(box->objectName() + QStringLiteral("Range"));
    range->setEnabled(false); // drawn as a hint
    layout->addWidget(range);
    return row;
}

} // namespace snapid::studio
