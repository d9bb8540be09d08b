"""OpenFOAM interFoam reference plugin (Debian's openfoam, ESI v1912).

Modules: ``foamdict`` (dictionary serializer and parser), ``mesh`` (orthogonal meshes:
blockMesh for box tanks, castellated polyMesh for beds and structures; polyMesh
reader), ``casewriter`` (the case's dictionaries, 0/ fields and ``write_case``),
``checks`` (input checks, the manifest's ``check``), ``sampling`` (probes and the
function objects), ``solitary_inlet`` (the solitary inlet's boundaryData), ``waves``
(the inlet's wave model), ``streamfunction`` (Fenton's Fourier wave solver),
``runner`` (OpenFOAM tools, MPI, log following), ``parser`` (postProcessing -> the
results contract), ``plugin`` (``OpenFOAMPlugin``), ``diagnose`` (checks the installed
OpenFOAM's ``fvc::reconstruct`` on non-orthogonal cells). See docs/openfoam.md.
"""
__version__ = "0.1.0"
