# The installed package of polyaudit, for find_package(polyaudit CONFIG):
#   polyaudit::cli         the command (an imported executable)
#   polyaudit::plugin      the plugin ABI: link it for <polyaudit/plugin.h>
#   polyaudit_add_regression(NAME n CORPUS dir PLUGINS ...)   see PolyauditRegression.cmake
include("${CMAKE_CURRENT_LIST_DIR}/polyauditTargets.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/PolyauditRegression.cmake")
