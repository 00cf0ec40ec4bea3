/**
 * The figures: PNG files drawn with JFreeChart in headless mode. The paper's Figures 5 to 9 from a
 * sweep's {@code episodes.csv} ({@code PaperFigures}), an error-against-parameter plot for any sweep
 * ({@code SweepFigure}), the comparison figures ({@code ComparisonFigures}), a picture of one learnt
 * arm ({@code ArmFigure}, {@code SpatialArmFigure}), a two-perception projection of a learner's
 * validity ranges ({@code ContextProjectionFigure}) and a CSV dump of a learner's contexts
 * ({@code SnapshotCsv}). They read CSV files by header name, so column order does not matter, and
 * every PNG is written to a temporary file in the target folder, then moved into place.
 *
 * <p>JFreeChart is an optional dependency: only this package needs it, and without it every entry
 * point that draws throws an {@link java.lang.IllegalStateException} that names the artifact and
 * version to add ({@code org.jfree:jfreechart}, the version in the pom) before doing any work.
 *
 * <p><b>Not part of the stable API</b>: the public types of this package are public for the command line and the studies
 * only, and may change in any release.
 */
package io.github.cnl.figures;
