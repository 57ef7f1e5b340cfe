"""Where the Python tests find their data: set by ctest (tests/CMakeLists.txt), or by hand."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("SRPS_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture
def cgal_mesh():
    """A mesh of libcgal-demo's data, unpacked by the build; skips when absent."""
    folder = pathlib.Path(os.environ.get("SRPS_CGAL_MESHES", ""))

    def find(name):
        path = folder / name
        if not path.is_file():
            pytest.skip(f"{path} is missing (Debian libcgal-demo has it; SRPS_CGAL_MESHES)")
        return path.resolve()

    return find


@pytest.fixture
def shared_data():
    """The shared multi-view data sets beside the repository; skips when absent."""
    folder = pathlib.Path(os.environ.get("SRPS_DATA", SOURCE.parent / "shared" / "data"))
    if not folder.is_dir():
        pytest.skip(f"{folder} is missing (the shared data sets; SRPS_DATA)")
    return folder


@pytest.fixture
def srps_command():
    """The srps command of the same build, to compare the module with."""
    path = pathlib.Path(os.environ.get("SRPS_BIN", ""))
    if not path.is_file():
        pytest.skip("SRPS_BIN does not name the srps command")
    return path.resolve()
