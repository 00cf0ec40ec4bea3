/**
 * Figures of the learner and of its experiments, written as PNG files with JFreeChart in headless
 * mode: the paper's Figures 5 to 9 from a sweep's {@code episodes.csv} ({@link
 * io.github.cnl.experiment.figures.PaperFigures}), a generic error-against-parameter plot for any
 * sweep ({@link io.github.cnl.experiment.figures.SweepFigure}), a picture of one learnt arm ({@link
 * io.github.cnl.experiment.figures.ArmFigure}), a two-perception projection of a learner's validity
 * ranges ({@link io.github.cnl.experiment.figures.ContextProjectionFigure}) and a CSV dump of a
 * learner's contexts ({@link io.github.cnl.experiment.figures.SnapshotCsv}).
 *
 * <p>The package reads CSV files by header name, so their column order does not matter; it depends
 * on the core's snapshot types only, never on the arm or experiment classes. Every PNG is written to
 * a temporary file in the target folder and then moved into place, so a reader never sees half a
 * picture. JFreeChart is an optional dependency of the library: only this package needs it, and
 * without it every entry point that draws throws an {@link java.lang.IllegalStateException} that
 * names the artifact and version to add ({@code org.jfree:jfreechart}, the version in the pom),
 * before doing any work.
 */
package io.github.cnl.experiment.figures;
