"""The Sample UI tab: real Qt widgets seen through the effect, and still usable.

The widgets live in a panel that is a window Qt never puts on screen (`WA_DontShowOnScreen`), so
it paints, has focus and reacts like a shown one. Whenever it asks to be repainted the preview
grabs it into an image, feeds that to the effect as s0 and shows the result; mouse and keyboard
events on the view are forwarded to the real widgets at the same place (identity mapping: the
effect is assumed not to move the controls).
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QEvent, QPoint, QPointF, Qt, Signal
from PySide6.QtGui import QKeyEvent, QMouseEvent, QWheelEvent
from PySide6.QtWidgets import (
    QApplication,
    QCheckBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QListWidget,
    QProgressBar,
    QPushButton,
    QRadioButton,
    QSlider,
    QVBoxLayout,
    QWidget,
)

from .image_view import ImageView, array_of


class SampleUiPanel(QWidget):
    """A small form of everyday controls, kept off screen. ``changed`` fires when it needs a repaint."""

    changed = Signal()

    def __init__(self) -> None:
        super().__init__(None)
        self.setAttribute(Qt.WidgetAttribute.WA_DontShowOnScreen)
        self.setAttribute(Qt.WidgetAttribute.WA_QuitOnClose, False)  # closing the editor still quits
        self.setAutoFillBackground(True)  # an opaque picture: the effect sees real pixels everywhere
        self.setWindowTitle("Sample UI")
        layout = QVBoxLayout(self)
        title = QLabel("<b>Sample UI</b>: these controls are live")
        layout.addWidget(title)
        form = QGroupBox("Order")
        grid = QGridLayout(form)
        grid.addWidget(QLabel("Name"), 0, 0)
        self.text_box = QLineEdit("Type here")
        grid.addWidget(self.text_box, 0, 1)
        grid.addWidget(QLabel("Amount"), 1, 0)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, 100)
        self.slider.setValue(40)
        grid.addWidget(self.slider, 1, 1)
        self.progress = QProgressBar()
        self.progress.setValue(40)
        self.slider.valueChanged.connect(self.progress.setValue)
        grid.addWidget(self.progress, 2, 1)
        layout.addWidget(form)
        row = QHBoxLayout()
        self.list = QListWidget()
        self.list.addItems(["Apples", "Bananas", "Cherries", "Dates", "Elderberries"])
        self.list.setCurrentRow(1)
        row.addWidget(self.list)
        options = QVBoxLayout()
        self.check = QCheckBox("Gift wrap")
        self.check.setChecked(True)
        options.addWidget(self.check)
        options.addWidget(QRadioButton("Standard"))
        options.addWidget(QRadioButton("Express"))
        options.addStretch(1)
        row.addLayout(options)
        layout.addLayout(row)
        buttons = QHBoxLayout()
        self.button = QPushButton("OK")
        self.cancel = QPushButton("Cancel")
        self.clicks = 0
        self.status = QLabel("Not clicked yet")
        self.button.clicked.connect(self._clicked)
        buttons.addWidget(self.status, 1)
        buttons.addWidget(self.button)
        buttons.addWidget(self.cancel)
        layout.addLayout(buttons)
        self.resize(480, 360)
        self._grabber: QWidget | None = None

    def _clicked(self) -> None:
        self.clicks += 1
        self.status.setText(f"Clicked {self.clicks} time{'s' if self.clicks != 1 else ''}")

    def event(self, event: QEvent) -> bool:
        if event.type() == QEvent.Type.UpdateRequest:
            self.changed.emit()
        return super().event(event)

    def snapshot(self) -> np.ndarray:
        """The panel as it looks now: premultiplied (opaque) RGBA8."""
        return array_of(self.grab().toImage())

    # ---- forwarded input (positions in panel coordinates)
    def deliver_mouse(self, kind: QEvent.Type, pos: QPointF, button: Qt.MouseButton, buttons: Qt.MouseButton,
                      modifiers: Qt.KeyboardModifier) -> None:
        """A mouse event at ``pos``, delivered as Qt would: the press target keeps the mouse until
        the release (implicit grab), a click gives focus to a widget that takes it."""
        target = self._grabber if self._grabber is not None else (self.childAt(pos.toPoint()) or self)
        if kind == QEvent.Type.MouseButtonPress:
            self._grabber = target
            if target.focusPolicy() & Qt.FocusPolicy.ClickFocus:
                target.setFocus(Qt.FocusReason.MouseFocusReason)
        elif kind == QEvent.Type.MouseButtonRelease:
            self._grabber = None
        local = QPointF(target.mapFrom(self, pos.toPoint()))
        event = QMouseEvent(kind, local, QPointF(target.mapToGlobal(local)), button, buttons, modifiers)
        QApplication.sendEvent(target, event)

    def deliver_wheel(self, pos: QPointF, event: QWheelEvent) -> None:
        target = self.childAt(pos.toPoint()) or self
        local = QPointF(target.mapFrom(self, pos.toPoint()))
        forwarded = QWheelEvent(local, QPointF(target.mapToGlobal(local)), event.pixelDelta(), event.angleDelta(),
                                event.buttons(), event.modifiers(), event.phase(), event.inverted())
        QApplication.sendEvent(target, forwarded)

    def deliver_key(self, event: QKeyEvent) -> None:
        target = self.focusWidget() or self
        forwarded = QKeyEvent(event.type(), event.key(), event.modifiers(), event.text(), event.isAutoRepeat(), event.count())
        QApplication.sendEvent(target, forwarded)


class SampleUiView(ImageView):
    """Shows the panel through the effect and hands the user's input to the panel's widgets."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.panel = SampleUiPanel()
        self.stretch = "fill"  # the panel takes the view's size: input maps one to one
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setMouseTracking(True)
        self.destroyed.connect(self.panel.deleteLater)
        self.panel.show()
        self.source_size = (self.panel.width(), self.panel.height())

    def set_stretch(self, mode: str) -> None:
        """Ignored: the panel is laid out at the view's size, so there is nothing to stretch."""

    def panel_pos(self, pos: QPointF) -> QPointF:
        """A view position in panel coordinates."""
        rect = self.image_rect()
        if rect.width() <= 0 or rect.height() <= 0:
            return pos
        return QPointF(
            (pos.x() - rect.x()) * self.panel.width() / rect.width(),
            (pos.y() - rect.y()) * self.panel.height() / rect.height(),
        )

    def view_pos(self, widget: QWidget, point: QPoint) -> QPointF:
        """Where a point of one of the panel's widgets appears in the view (for tests and tools)."""
        p = widget.mapTo(self.panel, point)
        rect = self.image_rect()
        return QPointF(rect.x() + p.x() * rect.width() / self.panel.width(), rect.y() + p.y() * rect.height() / self.panel.height())

    def resizeEvent(self, event) -> None:
        self.panel.resize(max(1, self.width()), max(1, self.height()))
        self.source_size = (self.panel.width(), self.panel.height())
        super().resizeEvent(event)

    def _forward(self, event: QMouseEvent) -> None:
        self.panel.deliver_mouse(event.type(), self.panel_pos(event.position()), event.button(), event.buttons(), event.modifiers())
        event.accept()

    mousePressEvent = _forward
    mouseReleaseEvent = _forward
    mouseMoveEvent = _forward
    mouseDoubleClickEvent = _forward

    def wheelEvent(self, event: QWheelEvent) -> None:
        self.panel.deliver_wheel(self.panel_pos(event.position()), event)
        event.accept()

    def keyPressEvent(self, event: QKeyEvent) -> None:
        self.panel.deliver_key(event)

    def keyReleaseEvent(self, event: QKeyEvent) -> None:
        self.panel.deliver_key(event)

    def focusNextPrevChild(self, next: bool) -> bool:
        return False  # Tab belongs to the panel's widgets, not to the editor's focus chain
